/* bind_init.h — the geometry builtins' libraries, one init function per file of src/bind,
 * started from the table in bind_init.c by lisp_init (lisp.h "Start-up"). */
#ifndef DESSIN_BIND_INIT_H
#define DESSIN_BIND_INIT_H

void init_bind_plate(void);
void init_bind_solid(void);
void init_bind_pose(void);
void init_bind_files(void);
void init_bind_model(void);
void init_bind_render(void);
void init_bind_view(void);
void init_bind_select(void);

#endif
