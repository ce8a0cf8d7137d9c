/* Bugs the fuzzer found in litgl's GL front, each as the call sequence
 * fuzz-run's minimizer reduced it to, in a fresh OSMesa context.  This
 * file is built twice: linked to litgl (fuzz-found) and to OSMesa alone
 * (fuzz-found-mesa, which shows the expected answers are Mesa 22.3.6's).
 * LITGL_BYPASS is no such reference: litgl still tracks glBegin/glEnd
 * and answers glGetError itself there. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

enum { MAX_ERRORS = 16 };

typedef struct errors {
    int n;
    GLenum e[MAX_ERRORS];
} errors;

static errors *now;
static int failures;

static void get_error(void)
{
    if (now->n < MAX_ERRORS)
        now->e[now->n++] = glGetError();
}

static errors run(void (*fn)(void))
{
    static unsigned char pixels[16 * 16 * 4];
    errors out = {0, {0}};
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        failures++;
        return out;
    }
    now = &out;
    fn();
    glEnd();
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return out;
}

static void check(const char *name, void (*fn)(void), const GLenum *expected, int n)
{
    errors got = run(fn);
    int bad = got.n != n;
    for (int k = 0; !bad && k < n; k++)
        bad = got.e[k] != expected[k];
    if (!bad) {
        printf("ok %s\n", name);
        return;
    }
    failures++;
    fprintf(stderr, "FAIL %s: expected", name);
    for (int k = 0; k < n; k++)
        fprintf(stderr, " 0x%x", expected[k]);
    fprintf(stderr, ", got");
    for (int k = 0; k < got.n; k++)
        fprintf(stderr, " 0x%x", got.e[k]);
    fprintf(stderr, "\n");
}

/* fuzz-run seed 1: glGetError between glBegin and glEnd is itself the
 * error: it returns 0 and records GL_INVALID_OPERATION, which the next
 * glGetError after glEnd returns. */
static void get_error_in_begin(void)
{
    glBegin(GL_TRIANGLES);
    get_error();
    get_error();
    glEnd();
    get_error();
    get_error();
}

/* fuzz-run seeds 2 and 6: GL keeps one error, the first, until
 * glGetError reads it; litgl kept its own (here glEndList outside a list)
 * besides the backend's (glViewport with a negative size), and answered
 * both. */
static void backend_error_first(void)
{
    glViewport(0, 0, -1, -1);
    glEndList();
    get_error();
    get_error();
}

static void litgl_error_first(void)
{
    glEndList();
    glViewport(0, 0, -1, -1);
    get_error();
    get_error();
    glBegin(GL_LINES); /* between glBegin and glEnd, both again */
    glEndList();
    glEnd();
    glViewport(0, 0, -1, -1);
    get_error();
    get_error();
}

/* fuzz-run seeds 8, 10, 16: glGenLists answers one past the largest
 * name ever used (Mesa's hash keeps its largest key; deleting a list does
 * not lower it); litgl answered the first free name. */
static GLuint names[4];

static void gen_lists_after_largest(void)
{
    glNewList(9, GL_COMPILE);
    glEndList();
    names[0] = glGenLists(1);
    glDeleteLists(9, 2);
    names[1] = glGenLists(2);
    names[2] = glGenLists(1);
    get_error();
}

int main(void)
{
    static const GLenum no_error[] = {GL_NO_ERROR};
    check("gen-lists-after-largest", gen_lists_after_largest, no_error, 1);
    if (names[0] != 10 || names[1] != 11 || names[2] != 13) {
        failures++;
        fprintf(stderr, "FAIL gen-lists-after-largest: names %u %u %u, expected 10 11 13\n", names[0], names[1],
                names[2]);
    }
    static const GLenum backend_first[] = {GL_INVALID_VALUE, GL_NO_ERROR};
    static const GLenum litgl_first[] = {GL_INVALID_OPERATION, GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR};
    check("backend-error-first", backend_error_first, backend_first, 2);
    check("litgl-error-first", litgl_error_first, litgl_first, 4);
    static const GLenum in_begin[] = {GL_NO_ERROR, GL_NO_ERROR, GL_INVALID_OPERATION, GL_NO_ERROR};
    check("get-error-in-begin", get_error_in_begin, in_begin, 4);
    return failures ? 1 : 0;
}
