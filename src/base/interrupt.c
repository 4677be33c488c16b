/* interrupt.c — the storage of the Ctrl-C flag (see interrupt.h). */
#include "base/interrupt.h"

volatile sig_atomic_t interrupt_flag;
