/* imagefile.h — the program's own image files: PNG (8-bit RGB, its zlib stream from
 * deflate.h, a filter chosen per row), animated PNG (APNG) and binary PPM, chosen by the file
 * name and written atomically (filereplace.h). Rows are written as they come, so a picture
 * of any size needs only a few rows of memory. */
#ifndef DESSIN_IMAGEFILE_H
#define DESSIN_IMAGEFILE_H

#include "geom/deflate.h"

/* How hard PNG compresses from the next picture on: 0 stored (no compression, rows
 * unfiltered) .. PNG_MAX_LEVEL (the smallest files): deflate's level (deflate_set_level) and
 * the row filters that go with it. Each level always gives the same bytes for the same
 * pixels. Returns the previous level; a negative LEVEL only asks. */
#define PNG_MAX_LEVEL DEFLATE_MAX_LEVEL
#define PNG_DEFAULT_LEVEL DEFLATE_DEFAULT_LEVEL
int png_set_level(int level);

/* Image files, written atomically. A path ending in ".ppm" (any case) gives a binary PPM
 * (P6), anything else a PNG (8-bit RGB).
 * image_row takes WIDTH*3 bytes, rows top to bottom; after HEIGHT rows image_end commits.
 * Any error leaves the target as it was; image_abort gives up without error. */
typedef struct ImageFile ImageFile;
int  image_begin(ImageFile **out, const char *path, int width, int height);
int  image_row(ImageFile *im, const unsigned char *rgb);
int  image_end(ImageFile *im);
void image_abort(ImageFile *im);
int  image_is_ppm(const char *path);

/* An animated PNG (APNG, played in a loop) of FRAMES pictures of WIDTH x HEIGHT, each shown
 * DELAY_NUM/DELAY_DEN seconds: image_row takes FRAMES * HEIGHT rows, the frames one after
 * the other, and image_end commits. Each frame is a whole picture (its own zlib stream;
 * the first is also the still image for viewers without animation). */
int  image_begin_apng(ImageFile **out, const char *path, int width, int height, int frames,
                      int delay_num, int delay_den);

/* A whole picture at once (WIDTH*HEIGHT*3 bytes, rows top to bottom). */
int  image_write(const char *path, int width, int height, const unsigned char *rgb);

#endif
