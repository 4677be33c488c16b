/* lineedit — the REPL's line editor, written here over termios (no library). Used only
 * when standard input and output are both a terminal and TERM is set and not "dumb";
 * otherwise the REPL reads plain lines.
 *
 * Keys: Left/Right, Ctrl-B/F: a character; Alt-B/F, Ctrl-Left/Right: a word; Home/End,
 * Ctrl-A/E: the line's ends; Backspace, Delete, Ctrl-D: delete (Ctrl-D on an empty line:
 * end of input); Ctrl-K/U: kill to the end/start; Ctrl-W, Alt-Backspace: kill the word
 * before; Alt-D: kill the word after; Ctrl-Y: yank the last kill; Ctrl-T: transpose;
 * Ctrl-L: clear the screen; Up/Down, Ctrl-P/N: history; Ctrl-R: incremental search back
 * through the history (Ctrl-R again: the next older match; Enter takes it and submits;
 * Ctrl-G cancels; any other key takes it and acts); Tab: completes the symbol before the
 * cursor (the longest common part; when that adds nothing, the list of names); Ctrl-C:
 * drops the line. A ")" typed shows its "(" for a moment, on this line or on a row above
 * (lineedit_set_above). Every escape sequence is read
 * whole: the ones not bound (F-keys, mouse, paste brackets) are dropped, never inserted.
 * Every wait for a key goes through waitio_readable, so the waitio source is served while
 * the editor waits. Plain C, no Lisp. */
#ifndef DESSIN_LINEEDIT_H
#define DESSIN_LINEEDIT_H
#include <stddef.h>

enum { LE_LINE, LE_EOF, LE_INTERRUPT, LE_ERROR };

/* 1 when standard input and output are terminals and TERM is set and not "dumb". */
int lineedit_usable(void);

/* Reads one line after PROMPT. LE_LINE: *line is the text (malloc'd, without newline);
 * LE_EOF: Ctrl-D on an empty line or end of input; LE_INTERRUPT: Ctrl-C (the line is
 * dropped); LE_ERROR: the terminal failed. */
int lineedit_read(const char *prompt, char **line);

/* Completion: FN calls ADD(ctx, name) for each name starting with the N bytes of PREFIX
 * (names may repeat; case is ignored). */
typedef void (*LineeditAdd)(void *ctx, const char *name);
typedef void (*LineeditComplete)(const char *prefix, size_t n, LineeditAdd add, void *ctx);
void lineedit_set_completion(LineeditComplete fn);

/* History: loads PATH (the last LINEEDIT_HISTORY_MAX lines) and appends every later
 * lineedit_history_add there, so the history outlives the session. PATH NULL: in memory only. */
#define LINEEDIT_HISTORY_MAX 1000
void lineedit_history_load(const char *path);
/* Adds LINE (not blank, not the same as the newest). */
void lineedit_history_add(const char *line);

/* The rows shown just above the next line, prompts included, each ending in a newline --
 * the earlier lines of a form still open -- so that a ")" typed can show a "(" there.
 * NULL or "": none. */
void lineedit_set_above(const char *rows);

/* Writes TEXT above the line being edited, which is drawn again under it; when no line is
 * being edited, TEXT is just written to standard output. For output made while the REPL
 * waits (work run by the waitio source, such as the viewer's "picked: ..." line). */
void lineedit_print_above(const char *text);

#endif
