/* core.h — what the interpreter's own files share beyond lisp.h: closures, and the runtime
 * headers almost every file needs (gc.h, control.h, symbols.h, streams.h, lists.h), included
 * here so a library file includes core.h and its own header. The evaluator's interface is
 * eval.h, the layout of compiled code node.h. */
#ifndef DESSIN_CORE_H
#define DESSIN_CORE_H

#include "lisp/lisp.h"
#include "lisp/gc.h"
#include "lisp/control.h"
#include "lisp/symbols.h"
#include "lisp/streams.h"
#include "lisp/lists.h"

/* A closure: a compiled lambda (a LambdaNode, node.h) plus its captured boxes. */
typedef struct { ObjHeader h; V lambda; V env; V name; } Closure;
#define CLO(v) ((Closure *)(v))
enum { CLO_MACRO = 1 };

#endif
