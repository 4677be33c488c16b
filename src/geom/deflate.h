/* deflate.h — the program's own zlib coder (RFC 1950/1951) and the checksums of zlib and PNG:
 * CRC-32, Adler-32, a whole stream at once (zlib_compress) or streamed (Deflate), at a chosen
 * effort. The PNG writer (imagefile.h) is its user. */
#ifndef DESSIN_DEFLATE_H
#define DESSIN_DEFLATE_H

#include <stddef.h>
#include <stdint.h>

uint32_t crc32_update(uint32_t crc, const void *p, size_t n);     /* start from 0 */
uint32_t adler32_update(uint32_t adler, const void *p, size_t n); /* start from 1 */

/* A zlib stream (RFC 1950/1951) of IN in freshly allocated *OUT. 0 or GEOM_ENOMEM. */
int zlib_compress(const unsigned char *in, size_t n, unsigned char **out, size_t *outn);

/* How hard deflate compresses from the next stream on: 0 stored (no compression) ..
 * DEFLATE_MAX_LEVEL (the smallest streams); each level always gives the same bytes for the
 * same input. Returns the previous level; a negative LEVEL only asks. */
#define DEFLATE_MAX_LEVEL 4
#define DEFLATE_DEFAULT_LEVEL 1
int deflate_set_level(int level);

/* Streaming deflate: bytes go in by deflate_feed, the zlib stream comes out through EMIT
 * (which returns 0, or an error code that stops the stream and is returned). */
typedef struct Deflate Deflate;
typedef int (*DeflateEmit)(void *ctx, const unsigned char *p, size_t n);
Deflate *deflate_new(DeflateEmit emit, void *ctx);          /* NULL when out of memory */
int  deflate_feed(Deflate *d, const unsigned char *p, size_t n);
int  deflate_finish(Deflate *d);                            /* final block and Adler-32 */
void deflate_free(Deflate *d);

#endif
