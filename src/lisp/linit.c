/* linit.c — start-up of the Lisp core (lisp.h "Start-up"): the bootstrap, then one explicit
 * table of the core's libraries, started in order (a later library may redefine what an
 * earlier one defined), then the host's table. Every entry names a function that exists: a
 * missing one is a link error. A library added to src/lisp gets a header with its init
 * function and a line here. */
#include "lisp/core.h"
#include "lisp/boot.h"
#include "lisp/builtins.h"
#include "lisp/eval.h"
#include "lisp/files.h"
#include "lisp/format.h"
#include "lisp/hash.h"
#include "lisp/lists.h"
#include "lisp/loop.h"
#include "lisp/numbers.h"
#include "lisp/printer.h"
#include "lisp/random.h"
#include "lisp/reader.h"
#include "lisp/sequences.h"
#include "lisp/strings.h"
#include "lisp/structs.h"
#include "lisp/toplevel.h"

#include <sys/resource.h>

static const LispLib core_libs[] = {
    { "lists", init_lists },          /* cons, car, list, funcall, apply, the predicates */
    { "builtins", init_builtins },    /* eval, symbols, values, types, conditions, load, time */
    { "toplevel", init_toplevel },    /* %form-location; help, apropos, describe */
    { "numbers", init_numbers },
    { "reader", init_reader },
    { "printer", init_printer },      /* and the pretty printer's variables */
    { "prelude", boot_load_prelude }, /* when, dolist, setf ...: before the code that uses them */
    { "strings", init_strings },      /* also characters and vectors */
    { "sequences", init_sequences },
    { "conses", init_conses },
    { "hash", init_hash },
    { "format", init_format },
    { "loop", init_loop },
    { "files", init_files },
    { "random", init_random },
    { "structs", init_structs },
    { NULL, NULL }
};

static void open_libs(const LispLib *libs)
{
    for (const LispLib *l = libs; l && l->init; l++) l->init();
}

void lisp_set_cstack(char *top, size_t size)
{
    size_t margin = size / 8 > (1u << 20) ? size / 8 : (1u << 20);
    if (margin > (64u << 20)) margin = 64u << 20;
    cstack_limit = top - size + margin;
}

void lisp_start(int argc, char **argv, const LispLib *host_libs)
{
    (void)argc; (void)argv;
    static int done;
    if (done) return;
    done = 1;
    if (!cstack_limit) {
        char here;
        struct rlimit rl;
        size_t size = 8u << 20;
        if (getrlimit(RLIMIT_STACK, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY && rl.rlim_cur < ((rlim_t)1 << 32))
            size = (size_t)rl.rlim_cur;
        lisp_set_cstack(&here, size - (256u << 10));
    }
    gc_inhibit++;
    symbols_init();
    eval_init();
    builtins_boot();
    open_libs(core_libs);
    open_libs(host_libs);
    builtins_mark_standard();
    gc_inhibit--;
}
