/* A long lit glBegin/glEnd of independent primitives is lit and drawn in
 * pieces (src/vertex/immediate.c), so its memory stays bounded, and the
 * output is what Mesa draws:
 * - 60 000 triangles (several pieces) with a glMaterial every 7th
 *   triangle, colour material from glColor and a second texture unit that
 *   starts varying midway: per vertex in feedback against Mesa;
 * - 2 M points under an address-space limit of 128 MiB above what the
 *   process maps at glBegin (buffered whole, litgl would need about
 *   260 MiB and drop the draw with GL_OUT_OF_MEMORY): rendered against
 *   Mesa, every point lit.  The limit is skipped under AddressSanitizer,
 *   whose shadow memory cannot live under one. */
#define _DEFAULT_SOURCE 1
#define GL_GLEXT_PROTOTYPES 1
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "sources_util.h"

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif

static uint32_t rng;

static float rnd(void)
{
    rng = rng * 1664525u + 1013904223u;
    return (float)(rng >> 8) / 16777216.0f;
}

enum { TRIANGLES = 60000 };

static void s_long_triangles(void *u)
{
    (void)u;
    su_view();
    su_color_material();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    rng = 12345;
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < TRIANGLES; t++) {
        if (t % 7 == 0) {
            GLfloat amb[4] = {rnd(), rnd(), rnd(), 1};
            glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
        }
        if (t == TRIANGLES / 2)
            glMultiTexCoord2f(GL_TEXTURE1, 0.5f, 0.25f);
        float cx = 5 * rnd() - 2.5f, cy = 5 * rnd() - 2.5f;
        for (int k = 0; k < 3; k++) {
            glColor3f(rnd(), rnd(), rnd());
            glNormal3f(rnd() - 0.5f, rnd() - 0.5f, 1);
            glVertex3f(cx + 0.3f * rnd(), cy + 0.3f * rnd(), 0);
        }
    }
    glEnd();
}

/* ---- memory ---- */

enum { POINTS = 2000000 };
static const rlim_t BUDGET = (rlim_t)128 << 20;

static rlim_t mapped_now(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (f) {
        if (fscanf(f, "%lu", &pages) != 1)
            pages = 0;
        fclose(f);
    }
    return (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE);
}

static void s_many_points(void *u)
{
    bool limit = u != NULL;
    su_view();
    struct rlimit old;
    getrlimit(RLIMIT_AS, &old);
    if (limit) {
        struct rlimit lim = {mapped_now() + BUDGET, old.rlim_max};
        setrlimit(RLIMIT_AS, &lim);
    }
    rng = 777;
    glBegin(GL_POINTS);
    for (int i = 0; i < POINTS; i++) {
        glNormal3f(rnd() - 0.5f, rnd() - 0.5f, 1);
        glVertex3f(6 * rnd() - 3, 6 * rnd() - 3, 0);
    }
    glEnd();
    glFinish();
    if (limit)
        setrlimit(RLIMIT_AS, &old);
}

int main(void)
{
    su_parity("60000 lit triangles in one glBegin/glEnd", s_long_triangles, NULL);
#ifdef UNDER_ASAN
    void *limit = NULL;
#else
    void *limit = (void *)1;
#endif
    long long before = t_lit_vertices();
    su_render_parity("2M points, 128 MiB address-space budget", s_many_points, limit, 2);
    long long lit = t_lit_vertices() - before;
    T_CHECK(lit == POINTS, "litgl lit %lld of %d points", lit, POINTS);
    printf("%s (%d failures)\n", t_failures ? "FAILED" : "ok", t_failures);
    return t_failures ? 1 : 0;
}
