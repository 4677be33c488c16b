/* bind_init — registers every builtin over the geometry kernel; called once at start-up. */
#include "bind/bind.h"

void init_bind_plate(void);
void init_bind_solid(void);
void init_bind_pose(void);
void init_bind_files(void);
void init_bind_model(void);
void init_bind_render(void);
void init_bind_view(void);
void init_bind_select(void);

void init_geometry_builtins(void)
{
    init_bind_plate();
    init_bind_solid();
    init_bind_pose();
    init_bind_files();
    init_bind_model();
    init_bind_render();
    init_bind_view();
    init_bind_select();
}
