/* test_builtins.c — builtins declared once: keyword names derived from the arglist at
 * registration (and the loud stop for a malformed definition), the builtin's own name as
 * self->name, and the cleanup stack that frees C memory when an error passes it (inside
 * FORMAT, inside a binding that uses scratch memory, inside a file write). */
#include "check.h"
#include "lisp/core.h"

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* ---- builtins defined here, as any library file defines them ---- */

DEFUN("%TEST-KEYS", test_keys, 1, -1, "(a &key ((:from start) 0) (end nil) size)",
      "Returns the list of its keyword values in arglist order (:unbound for absent ones).")
{
    V kv[3];
    lisp_keys(self, argc, argv, 1, kv);
    for (int i = 0; i < 3; i++) if (kv[i] == UNBOUND) kv[i] = lisp_keyword("UNBOUND");
    return lisp_list(3, kv[0], kv[1], kv[2]);
}

DEFUN("%TEST-NAME", test_name, 0, 0, "()", "Signals an error naming itself.")
{
    lisp_error("PROGRAM-ERROR", "%s: says its own name", self->name);
}

DEFUN("%TEST-NO-KEY", test_no_key, 0, -1, "(&rest r)", "Parses keywords without &key.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 0, kv);
    return NIL;
}

DEFUN("%TEST-FEW-SLOTS", test_few_slots, 0, -1, "(&key a b)", "Parses two keywords into one slot.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 0, kv);
    return NIL;
}

/* Takes N blocks of scratch memory, then signals when FAIL is true. */
DEFUN("%TEST-SCRATCH", test_scratch, 2, 2, "(n fail)", "Scratch memory, then maybe an error.")
{
    for (intptr_t i = 0; i < FIXNUM_VAL(argv[0]); i++) lisp_cleanup_alloc(64, self->name);
    if (!NILP(argv[1])) lisp_error("ERROR", "%s: failing with scratch memory held", self->name);
    return T;
}

static V dummy(int argc, V *argv) { (void)argc; (void)argv; return NIL; }

/* Runs f in a child process; 1 when the child died of SIGABRT with a message on stderr
 * containing both needles. */
static int aborts_saying(void (*f)(void), const char *needle1, const char *needle2)
{
    int fd[2];
    if (pipe(fd) != 0) return 0;
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0) return 0;
    if (pid == 0) {
        dup2(fd[1], 2);
        close(fd[0]);
        signal(SIGABRT, SIG_DFL);
        f();
        _exit(0);
    }
    close(fd[1]);
    char msg[1024];
    size_t n = 0;
    ssize_t k;
    while (n < sizeof msg - 1 && (k = read(fd[0], msg + n, sizeof msg - 1 - n)) > 0) n += (size_t)k;
    msg[n] = 0;
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    int ok = WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT && strstr(msg, needle1) &&
             strstr(msg, needle2);
    if (!ok) printf("  (child status %d, stderr: %s)\n", status, msg);
    return ok;
}

static struct BuiltinSpec bad_arglist = { "%BAD-ARGLIST", dummy, 1, -1, "(x &key (y 1)", "", 0, -1, NULL };
static struct BuiltinSpec bad_counts = { "%BAD-COUNTS", dummy, 1, 1, "(x y &optional z)", "", 0, -1, NULL };
static struct BuiltinSpec bad_lambda_word = { "%BAD-WORD", dummy, 1, -1, "(x &key a &optional b)", "", 0, -1, NULL };
static void register_bad_arglist(void) { lisp_register(&bad_arglist); }
static void register_bad_counts(void) { lisp_register(&bad_counts); }
static void register_bad_word(void) { lisp_register(&bad_lambda_word); }

static V call_form(const char *text, V *condition)
{
    V str = lisp_make_cstring(text), form = NIL, result = NIL;
    GC_PROTECT2(str, form);
    form = lisp_funcall(lisp_intern("READ-FROM-STRING"), 1, &str);
    V cond = NIL;
    if (lisp_funcall_catching(lisp_intern("EVAL"), 1, &form, &result, &cond)) result = UNBOUND;
    if (condition) *condition = cond;
    GC_UNPROTECT(2);
    return result;
}

static V call_no_key(void) { V a = lisp_keyword("A"); return lisp_funcall(lisp_intern("%TEST-NO-KEY"), 1, &a); }
static void run_no_key(void) { call_no_key(); }
static void run_few_slots(void) { call_form("(%test-few-slots :a 1)", NULL); }

static const char *message_of(V cond)
{
    return IS_PTR(cond) && OBJ(cond)->type == OT_CONDITION ? STR(lisp_condition_message(cond))->data : "";
}

int main(void)
{
    lisp_init(0, NULL);
    REGISTER(test_keys);
    REGISTER(test_name);
    REGISTER(test_no_key);
    REGISTER(test_few_slots);
    REGISTER(test_scratch);

    /* ---- arglists ---- */
    int min, max, nkeys;
    const char **keys, *why;
    int rc = lisp_arglist_parse("(plates &key name (caps t) ((:align do-align) t))", &min, &max,
                                &nkeys, &keys, &why);
    CHECK("arglist: name, (name default) and ((:kw var) default) give their keywords",
          rc == 0 && nkeys == 3 && !strcmp(keys[0], "NAME") && !strcmp(keys[1], "CAPS") &&
          !strcmp(keys[2], "ALIGN") && keys[3] == NULL);
    CHECK("arglist: one required argument, &key makes max -1", rc == 0 && min == 1 && max == -1);
    free(keys);
    rc = lisp_arglist_parse("(a &optional (b 2) c)", &min, &max, &nkeys, &keys, &why);
    CHECK("arglist: without &key there are no keywords", rc == 0 && nkeys == -1 && keys == NULL);
    CHECK("arglist: optionals count toward max", min == 1 && max == 3);
    rc = lisp_arglist_parse("(string\n &optional stream &key (start 0) end)", &min, &max, &nkeys, &keys, &why);
    CHECK("arglist: &optional before &key, over two lines", rc == 0 && nkeys == 2 && min == 1 &&
          max == -1 && !strcmp(keys[0], "START") && !strcmp(keys[1], "END"));
    free(keys);
    rc = lisp_arglist_parse("(key table [default] value)", &min, &max, &nkeys, &keys, &why);
    CHECK("arglist: a bracketed parameter is optional", rc == 0 && min == 3 && max == 4);
    rc = lisp_arglist_parse("(&key)", &min, &max, &nkeys, &keys, &why);
    CHECK("arglist: &key with no keywords", rc == 0 && nkeys == 0 && keys && keys[0] == NULL);
    free(keys);
    static const char *const malformed[] = { "(a b", "a b", "(&key (x 1)", "(&key x x)",
        "(&key a &optional b)", "(&rest a b)", "(&key (() 1))", "(a) b", "(&frob a)", "" };
    for (size_t i = 0; i < sizeof malformed / sizeof malformed[0]; i++) {
        why = NULL;
        rc = lisp_arglist_parse(malformed[i], &min, &max, &nkeys, &keys, &why);
        char name[96];
        snprintf(name, sizeof name, "arglist: \"%s\" is refused with a reason", malformed[i]);
        CHECK(name, rc == -1 && why && *why);
    }

    /* ---- keywords derived at registration ---- */
    V cond = NIL;
    V r = call_form("(%test-keys 0 :size 3 :from 1)", &cond);
    CHECK("keys: out[] in arglist order, ((:from start)) answers to :from",
          IS_CONS(r) && CAR(r) == MAKE_FIXNUM(1) && CAR(CDR(r)) == lisp_keyword("UNBOUND") &&
          CAR(CDR(CDR(r))) == MAKE_FIXNUM(3));
    r = call_form("(%test-keys 0 :end 7 :end 8)", &cond);
    CHECK("keys: the first of a repeated keyword wins", IS_CONS(r) && CAR(CDR(r)) == MAKE_FIXNUM(7));
    r = call_form("(%test-keys 0 :start 1)", &cond);
    CHECK_STR("keys: the variable's name is not the keyword",
              "%TEST-KEYS: unknown keyword argument :START", message_of(cond));
    r = call_form("(%test-keys 0 :size)", &cond);
    CHECK_STR("keys: an odd count names the builtin", "%TEST-KEYS: odd number of keyword arguments",
              message_of(cond));
    CHECK("registration stored the derived names in the spec",
          spec_test_keys.nkeys == 3 && !strcmp(spec_test_keys.keys[0], "FROM"));

    /* ---- a builtin's own name ---- */
    call_form("(%test-name)", &cond);
    CHECK_STR("self->name is the builtin's Lisp name", "%TEST-NAME: says its own name", message_of(cond));

    /* ---- defects stop the program, naming the builtin ---- */
    CHECK("a malformed arglist stops the registration",
          aborts_saying(register_bad_arglist, "%BAD-ARGLIST", "cannot be parsed"));
    CHECK("an arglist disagreeing with min/max stops the registration",
          aborts_saying(register_bad_counts, "%BAD-COUNTS", "disagrees with its arglist"));
    CHECK("a misplaced lambda-list keyword stops the registration",
          aborts_saying(register_bad_word, "%BAD-WORD", "cannot be parsed"));
    CHECK("lisp_keys in a builtin without &key stops the program",
          aborts_saying(run_no_key, "%TEST-NO-KEY", "no &key"));
    CHECK("lisp_keys with an out[] of another size stops the program",
          aborts_saying(run_few_slots, "%TEST-FEW-SLOTS", "1 slots for the 2 keywords"));
    /* every builtin of the program registered: so every arglist parsed and matched */
    CHECK("every library builtin registered (SKIN's keywords derived)",
          IS_FUNCTION(SYM(lisp_intern("SKIN"))->function));

    /* ---- the cleanup stack ---- */
    size_t top0 = lisp_cleanup_top;
    unsigned long run0 = lisp_cleanups_run;
    call_form("(%test-scratch 3 nil)", &cond);
    CHECK_INT("cleanup: a builtin's scratch is freed when it returns", 3, (long)(lisp_cleanups_run - run0));
    CHECK_INT("cleanup: and the stack is back", (long)top0, (long)lisp_cleanup_top);
    run0 = lisp_cleanups_run;
    r = call_form("(%test-scratch 5 t)", &cond);
    CHECK("cleanup: the failing builtin signalled", r == UNBOUND);
    CHECK_INT("cleanup: an error frees the scratch it passes", 5, (long)(lisp_cleanups_run - run0));
    CHECK_INT("cleanup: the stack is back after the error", (long)top0, (long)lisp_cleanup_top);
    run0 = lisp_cleanups_run;
    r = call_form("(handler-case (progn (%test-scratch 2 t) 1) (error () :caught))", &cond);
    CHECK("cleanup: handler-case catches it", r == lisp_keyword("CAUGHT"));
    CHECK_INT("cleanup: the handler's frame frees the scratch", 2, (long)(lisp_cleanups_run - run0));
    /* out-of-order release keeps the depths exit frames saved */
    void *a = lisp_cleanup_alloc(8, "TEST"), *b = lisp_cleanup_alloc(8, "TEST");
    size_t depth = lisp_cleanup_top;
    lisp_cleanup_done(a);
    CHECK_INT("cleanup: releasing below the top leaves a hole", (long)depth, (long)lisp_cleanup_top);
    lisp_cleanup_done(b);
    CHECK_INT("cleanup: releasing the top drops the hole too", (long)top0, (long)lisp_cleanup_top);
    void *c = lisp_cleanup_alloc(8, "TEST");
    CHECK("cleanup: keep hands the memory to the caller", lisp_cleanup_keep(c) == c && lisp_cleanup_top == top0);
    free(c);

    /* an error inside FORMAT: the output buffer and the parsed control string are freed */
    run0 = lisp_cleanups_run;
    r = call_form("(format nil \"~a and ~{~a~}\" 1 2)", &cond);
    CHECK("format: ~{ of a non-list signals", r == UNBOUND && strstr(message_of(cond), "FORMAT"));
    CHECK("format: its buffers were freed by the error", lisp_cleanups_run - run0 >= 2);
    CHECK_INT("format: the stack is back after the error", (long)top0, (long)lisp_cleanup_top);
    run0 = lisp_cleanups_run;
    r = call_form("(format nil \"~(~a ~{~a~}~)\" (list 1) (list 2 3))", &cond);
    CHECK("format: a good call still works", IS_STRING(r) && !strcmp(STR(r)->data, "(1) 23"));
    CHECK("format: and frees its buffers on return", lisp_cleanups_run - run0 >= 2 && lisp_cleanup_top == top0);

    /* inside bindings that use scratch memory */
    r = call_form("(defparameter *s* (skin (list (regular-plate 4 1) (regular-plate 4 1 :center '(0 0 1)))))", &cond);
    CHECK("binding: a solid to work on", r != UNBOUND);
    run0 = lisp_cleanups_run;
    r = call_form("(section-girth *s* 0.5 :part \"nope\" :level 0)", &cond);
    CHECK("binding: an unknown part is an error naming SECTION-GIRTH",
          r == UNBOUND && strstr(message_of(cond), "SECTION-GIRTH: solid has no part named nope"));
    CHECK_INT("binding: the part mask was freed by the error", 1, (long)(lisp_cleanups_run - run0));
    CHECK_INT("binding: the stack is back", (long)top0, (long)lisp_cleanup_top);
    run0 = lisp_cleanups_run;
    r = call_form("(plate '((0 0 0) (1 0 0) (1 1 oops)))", &cond);
    CHECK("binding: a bad point is an error naming PLATE", r == UNBOUND && strstr(message_of(cond), "PLATE"));
    CHECK_INT("binding: the points read so far were freed", 1, (long)(lisp_cleanups_run - run0));
    run0 = lisp_cleanups_run;
    r = call_form("(section-girth *s* 0.5 :part \"solid\" :level 1)", &cond);
    CHECK("binding: a good section", r != UNBOUND && lisp_to_double(r) > 0);
    CHECK_INT("binding: its mask and surface were freed on return", 2, (long)(lisp_cleanups_run - run0));

    /* inside a file write */
    run0 = lisp_cleanups_run;
    r = call_form("(write-obj *s* \"/nonexistent-folder/x.obj\")", &cond);
    CHECK("file: writing into a missing folder is a file-error naming WRITE-OBJ",
          r == UNBOUND && strstr(message_of(cond), "WRITE-OBJ"));
    CHECK_INT("file: the part-name array was freed by the error", 1, (long)(lisp_cleanups_run - run0));
    char path[] = "/tmp/dessin-test-builtins-XXXXXX";
    int fd = mkstemp(path);
    if (fd >= 0) { if (write(fd, "old\n", 4) != 4) {} close(fd); }
    char form[400];
    snprintf(form, sizeof form,
             "(with-open-file (f \"%s\" :direction :output :if-exists :supersede) "
             "(write-line \"new\" f) (format f \"~a ~{~a~}\" 1 2))", path);
    run0 = lisp_cleanups_run;
    r = call_form(form, &cond);
    CHECK("file: an error in FORMAT writing to a file signals", r == UNBOUND);
    CHECK("file: FORMAT's buffers were freed", lisp_cleanups_run - run0 >= 2);
    CHECK_INT("file: the stack is back", (long)top0, (long)lisp_cleanup_top);
    FILE *fp = fopen(path, "r");
    char line[16] = "";
    if (fp) { if (!fgets(line, sizeof line, fp)) line[0] = 0; fclose(fp); }
    CHECK_STR("file: the file keeps its old contents", "old\n", line);
    unlink(path);

    return check_status();
}
