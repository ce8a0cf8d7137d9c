/* compile_probe: every command litgl exports, called in a display list
 * being compiled (GL_COMPILE), once between glBegin and glEnd of the list
 * and once outside, with all-zero and all-one arguments (pointers to a
 * zeroed buffer).  One line per case: the errors GL raised at once, at
 * glEndList and when the list is called, or how the case died.
 *
 * Built twice: linked to litgl ahead of OSMesa, and to OSMesa alone.
 * compare_compile_probe.py runs both (litgl also under LITGL_BYPASS) and
 * reports every case whose line differs: a command litgl runs at once
 * where Mesa compiles it, or compiles where Mesa runs it, or judges
 * differently, shows as different errors.
 *
 * Each case runs in a fresh context, so a command that runs at once
 * cannot leak state into the next case; a crash or a hang (20 s) ends
 * the process, and the driver runs it again from the next case.  With
 * --fork each case runs instead in a child forked from a process holding
 * one context no case has touched: the same starting state, and a crash
 * or a hang ends only the child, whose line says how it died.  A fork
 * costs more than a context here (page tables are slow to copy in this
 * virtual machine: some 20 ms against 3 plain) but less under ASan,
 * whose allocator maps and unmaps Mesa's large allocations, some 30 MB a
 * context (8.9 against 14.5 CPU-s for 204 cases).
 *
 * Usage: compile-probe [--only PREFIX,...] [--kinds PREFIX,...] [--start CASE] [--list] [--fork]
 * (--kinds runs only the kinds named, as prefixes of KIND; --list names
 * the cases instead of running them)
 * Output: one line a case, "CASE NAME KIND NOW END CALL" (KIND list0,
 * list1, begin0, begin1: outside or inside the list's glBegin; outer0,
 * outer1: the list called between the program's glBegin and glEnd, where
 * Mesa's replay runs some commands and refuses others; all-zero or
 * all-one arguments; and, only when --kinds names them, imm0, imm1: the
 * command between the program's own glBegin and glEnd, no list: NOW is
 * inside, END after glEnd, CALL 0). */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "compile_probe.h"

enum { W = 8, H = 8, SCRATCH = 1 << 20 };

static unsigned char scratch[SCRATCH] __attribute__((aligned(64)));

typedef struct probe_case {
    const char *name;
    bool in_begin;  /* the list's own glBegin/glEnd around the command */
    bool outer;     /* the list called between the program's glBegin and glEnd */
    long i;
    double f;
    bool immediate; /* no list: between the program's glBegin and glEnd (opt-in) */
} probe_case;

static const probe_case cases[] = {
    {"list0", false, false, 0, 0.0, false},
    {"list1", false, false, 1, 1.0, false},
    {"begin0", true, false, 0, 0.0, false},
    {"begin1", true, false, 1, 1.0, false},
    {"outer0", false, true, 0, 0.0, false},
    {"outer1", false, true, 1, 1.0, false},
    {"imm0", true, false, 0, 0.0, true},
    {"imm1", true, false, 1, 1.0, true},
};

/* The command between the program's own glBegin and glEnd. */
static void run_immediate(const probe_command *cmd, void *fn, const probe_case *pc, char *out, size_t n)
{
    glBegin(GL_POINTS);
    cmd->call(fn, pc->i, pc->f, scratch);
    GLenum now = glGetError();
    glEnd();
    GLenum after = glGetError();
    snprintf(out, n, "0x%04x 0x%04x 0x%04x", now, after, 0u);
}

/* The case in this (child) process: the three errors, as text. */
static void run_case(const probe_command *cmd, void *fn, const probe_case *pc, char *out, size_t n)
{
    if (pc->immediate) {
        run_immediate(cmd, fn, pc, out, n);
        return;
    }
    glNewList(1, GL_COMPILE);
    if (pc->in_begin)
        glBegin(GL_POINTS);
    cmd->call(fn, pc->i, pc->f, scratch);
    GLenum now = glGetError();
    if (pc->in_begin)
        glEnd();
    glEndList();
    GLenum at_end = glGetError();
    if (pc->outer)
        glBegin(GL_POINTS);
    glCallList(1);
    if (pc->outer)
        glEnd();
    GLenum at_call = glGetError();
    snprintf(out, n, "0x%04x 0x%04x 0x%04x", now, at_end, at_call);
}

static unsigned char buffer[W * H * 4];

static OSMesaContext new_context(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "cannot create an OSMesa context\n");
        exit(2);
    }
    return ctx;
}

static void drop_context(OSMesaContext ctx)
{
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

/* The case's line, run in the current context. */
static void probe_here(int index, const probe_command *cmd, void *fn, const probe_case *pc)
{
    alarm(20);
    char line[128];
    run_case(cmd, fn, pc, line, sizeof line);
    alarm(0);
    printf("%d %s %s %s\n", index, cmd->name, pc->name, line);
    fflush(stdout);
}

/* How a child that printed no line ended, in the driver's words. */
static void print_death(int index, const probe_command *cmd, const probe_case *pc, int status)
{
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
        printf("%d %s %s died:hang\n", index, cmd->name, pc->name);
    else if (WIFSIGNALED(status))
        printf("%d %s %s died:signal%d\n", index, cmd->name, pc->name, WTERMSIG(status));
    else
        printf("%d %s %s died:exit%d\n", index, cmd->name, pc->name, WEXITSTATUS(status));
}

/* Runs the case in a child of this process, whose context no case has
 * touched, and prints its line.  The child ends with _exit: it frees
 * nothing, and it flushed what it printed.  scratch stays zero here:
 * only the children write into it. */
static void probe_forked(int index, const probe_command *cmd, void *fn, const probe_case *pc)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0) {
        perror("fork");
        exit(2);
    }
    if (pid == 0) {
        probe_here(index, cmd, fn, pc);
        _exit(0);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        ;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
        print_death(index, cmd, pc, status);
    fflush(stdout);
}

/* Runs the case in a fresh context of this process and prints its line. */
static void probe_fresh(int index, const probe_command *cmd, void *fn, const probe_case *pc)
{
    OSMesaContext ctx = new_context();
    memset(scratch, 0, sizeof scratch);
    probe_here(index, cmd, fn, pc);
    drop_context(ctx);
}

static void probe(int index, const probe_command *cmd, const probe_case *pc, bool forked)
{
    void *fn = (void *)OSMesaGetProcAddress(cmd->name);
    if (!fn) {
        printf("%d %s %s no-address\n", index, cmd->name, pc->name);
        return;
    }
    if (forked)
        probe_forked(index, cmd, fn, pc);
    else
        probe_fresh(index, cmd, fn, pc);
}

/* True when name starts with one of the comma-separated prefixes. */
static bool selected(const char *only, const char *name)
{
    while (only && *only) {
        size_t n = strcspn(only, ",");
        if (n && strncmp(only, name, n) == 0)
            return true;
        only += n + (only[n] == ',');
    }
    return only == NULL;
}

int main(int argc, char **argv)
{
    const char *only = NULL, *kinds = NULL;
    int first = 0;
    bool list = false, forked = false;
    for (int a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--list") == 0)
            list = true;
        else if (strcmp(argv[a], "--fork") == 0)
            forked = true;
        else if (strcmp(argv[a], "--only") == 0 && a + 1 < argc)
            only = argv[++a];
        else if (strcmp(argv[a], "--kinds") == 0 && a + 1 < argc)
            kinds = argv[++a];
        else if (strcmp(argv[a], "--start") == 0 && a + 1 < argc)
            first = atoi(argv[++a]);
    }
    /* The context every forked case starts from, in a process of one
     * thread (LP_NUM_THREADS=0 from the driver, and no shader cache, whose
     * writer thread a child would lack: a fork copies only its caller). */
    if (forked && !list)
        setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    OSMesaContext ctx = forked && !list ? new_context() : NULL;
    const int ncases = (int)(sizeof cases / sizeof cases[0]);
    for (int k = 0; k < probe_command_count; k++) {
        if (!selected(only, probe_commands[k].name))
            continue;
        for (int j = 0; j < ncases; j++)
            if (!selected(kinds, cases[j].name) || (cases[j].immediate && !kinds))
                continue;
            else if (k * ncases + j >= first && list)
                printf("%d %s %s\n", k * ncases + j, probe_commands[k].name, cases[j].name);
            else if (k * ncases + j >= first)
                probe(k * ncases + j, &probe_commands[k], &cases[j], forked);
    }
    if (ctx)
        drop_context(ctx);
    return 0;
}
