/* files.h — file and string streams for scripts (files.c): open/close (with-open-file's
 * output written to a temporary renamed over the file at close, so an error mid-write leaves
 * the old file), read-line/read-char/read from any input stream, probe-file, delete-file,
 * and the macros with-open-file and with-input-from-string. */
#ifndef DESSIN_FILES_H
#define DESSIN_FILES_H

#include "lisp/streams.h"

void files_stream_freed(Stream *s);   /* an unclosed WITH-OPEN-FILE stream: drop its temporary */
void init_files(void);

#endif
