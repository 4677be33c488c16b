/* files.h — reading back what a test wrote: a whole file as bytes, and the number of
 * entries in a folder (which proves a writer left no temporary file behind). */
#ifndef DESSIN_TEST_FILES_H
#define DESSIN_TEST_FILES_H

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>

/* The file's bytes, NUL-terminated so that text can be searched as a string; its length in
 * *n when n is not NULL. NULL when the file cannot be opened. The caller frees. */
static inline unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *p = malloc((size_t)len + 1);
    size_t got = fread(p, 1, (size_t)len, f);
    p[got] = 0;
    fclose(f);
    if (n) *n = got;
    return p;
}

/* Entries of folder d other than the dot files; 0 when it cannot be read. */
static inline int count_files(const char *d)
{
    DIR *dp = opendir(d);
    int n = 0;
    struct dirent *e;
    while (dp && (e = readdir(dp))) if (e->d_name[0] != '.') n++;
    if (dp) closedir(dp);
    return n;
}

#endif
