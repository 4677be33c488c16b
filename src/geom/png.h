/* png.h — the program's own image files: PNG (a zlib stream of its own deflate, CRC-32,
 * Adler-32, a filter chosen per row) and binary PPM, chosen by the file name. Rows are
 * written as they come, so a picture of any size needs only a few rows of memory. */
#ifndef DESSIN_PNG_H
#define DESSIN_PNG_H

#include <stddef.h>
#include <stdint.h>

uint32_t crc32_update(uint32_t crc, const void *p, size_t n);     /* start from 0 */
uint32_t adler32_update(uint32_t adler, const void *p, size_t n); /* start from 1 */

/* A zlib stream (RFC 1950/1951) of IN in freshly allocated *OUT. 0 or GEOM_ENOMEM. */
int zlib_compress(const unsigned char *in, size_t n, unsigned char **out, size_t *outn);

/* How hard deflate (and so PNG) compresses from the next stream on: 0 stored (no
 * compression) .. PNG_MAX_LEVEL (the smallest files); each level always gives the same bytes
 * for the same input. Returns the previous level; a negative LEVEL only asks. */
#define PNG_MAX_LEVEL 4
#define PNG_DEFAULT_LEVEL 1
int png_set_level(int level);

/* Streaming deflate: bytes go in by deflate_feed, the zlib stream comes out through EMIT
 * (which returns 0, or an error code that stops the stream and is returned). */
typedef struct Deflate Deflate;
typedef int (*DeflateEmit)(void *ctx, const unsigned char *p, size_t n);
Deflate *deflate_new(DeflateEmit emit, void *ctx);          /* NULL when out of memory */
int  deflate_feed(Deflate *d, const unsigned char *p, size_t n);
int  deflate_finish(Deflate *d);                            /* final block and Adler-32 */
void deflate_free(Deflate *d);

/* Image files, written atomically. A path ending in ".ppm" (any case) gives a binary PPM
 * (P6), anything else a PNG (8-bit RGB). WHO names the calling function in messages.
 * image_row takes WIDTH*3 bytes, rows top to bottom; after HEIGHT rows image_end commits.
 * Any error leaves the target as it was; image_abort gives up without error. */
typedef struct ImageFile ImageFile;
int  image_begin(ImageFile **out, const char *path, int width, int height, const char *who);
int  image_row(ImageFile *im, const unsigned char *rgb);
int  image_end(ImageFile *im);
void image_abort(ImageFile *im);
int  image_is_ppm(const char *path);

/* An animated PNG (APNG, played in a loop) of FRAMES pictures of WIDTH x HEIGHT, each shown
 * DELAY_NUM/DELAY_DEN seconds: image_row takes FRAMES * HEIGHT rows, the frames one after
 * the other, and image_end commits. Each frame is a whole picture (its own zlib stream;
 * the first is also the still image for viewers without animation). */
int  image_begin_apng(ImageFile **out, const char *path, int width, int height, int frames,
                      int delay_num, int delay_den, const char *who);

/* A whole picture at once (WIDTH*HEIGHT*3 bytes, rows top to bottom). */
int  image_write(const char *path, int width, int height, const unsigned char *rgb,
                 const char *who);

#endif
