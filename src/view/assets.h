/* assets.h — the page's files (src/view/page/), embedded at build time by the generator
 * src/view/tool/embed.c into a C table: name, content type, bytes. */
#ifndef DESSIN_VIEW_ASSETS_H
#define DESSIN_VIEW_ASSETS_H

#include <stddef.h>

typedef struct ViewAsset {
    const char *name;           /* the file name, served at /NAME */
    const char *type;           /* its Content-Type */
    const unsigned char *data;
    size_t len;
} ViewAsset;

extern const ViewAsset view_assets[];
extern const int view_nassets;

#endif
