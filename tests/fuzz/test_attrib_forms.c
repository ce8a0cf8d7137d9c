/* Current attributes that depend on the form of the call (its number of
 * components), found by the fuzzer (seed 600007).  Built twice: linked to
 * litgl (fuzz-attrib-forms) and to OSMesa alone (fuzz-attrib-forms-mesa,
 * which shows the expected values are Mesa 22.3.6's).
 *
 * Mesa's immediate-mode vertex keeps, per attribute, the size it holds and
 * the size last given.  A call with fewer components than the last one
 * fills the rest with 0, 0, 1 and lowers the last size; one with more, but
 * no more than the size held, raises neither.  So glColor4f, glColor3f,
 * glColor4f(alpha .3), glColor3f leaves alpha .3 where GL says 1, as long
 * as nothing reset the vertex between (a stray glVertex keeps the position
 * in it, so glBegin does not flush it; a state change that flushes the
 * vertex, glEnable, glFlush, resets the sizes).  litgl handed every colour
 * to the backend as glColor4f, and so answered GL's 1.  Texture
 * coordinates do the same in Mesa (glTexCoord2f after glTexCoord4f after
 * glTexCoord2f keeps the last r and q); litgl's lit blocks would need a
 * model of these sizes to follow, so they are left open. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>

static unsigned char pixels[16 * 16 * 4];
static int failures;

static OSMesaContext open_context(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        failures++;
        return NULL;
    }
    glClear(GL_COLOR_BUFFER_BIT);
    return ctx;
}

static void close_context(OSMesaContext ctx)
{
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
}

static void expect4(const char *name, GLenum pname, const float *want)
{
    float v[4];
    glGetFloatv(pname, v);
    bool ok = true;
    for (int k = 0; k < 4; k++)
        ok = ok && fabsf(v[k] - want[k]) < 1e-4f;
    if (ok) {
        printf("ok %s\n", name);
        return;
    }
    failures++;
    fprintf(stderr, "FAIL %s: got %g %g %g %g, Mesa %g %g %g %g\n", name, v[0], v[1], v[2], v[3], want[0], want[1],
            want[2], want[3]);
}

/* Seed 600007 (minimized): the point's alpha and the current colour's. */
static void color_three_after_four(void)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    glVertex3f(0.9f, -1.4f, 1.0f);
    glColor3us(60170, 42175, 40629); /* Mesa's glColor4f(..., 1) */
    glColor3f(0.6f, 0.4f, 0.3f);
    glColor4ub(0x9f, 0x52, 0xf6, 0x4c);
    glBegin(GL_POINTS);
    glColor3f(0.25f, 0.5f, 0.75f);
    glVertex2f(0.0625f, 0.0625f);
    glEnd();
    glFinish();
    const unsigned char *p = pixels + (8 * 16 + 8) * 4;
    bool ok = p[0] == 0x40 && p[1] == 0x80 && p[2] == 0xbf && p[3] == 0x4c;
    printf("%s color-three-after-four pixel\n", ok ? "ok" : "FAIL");
    if (!ok) {
        failures++;
        fprintf(stderr, "  pixel %02x %02x %02x %02x, Mesa 40 80 bf 4c\n", p[0], p[1], p[2], p[3]);
    }
    static const float want[4] = {0.25f, 0.5f, 0.75f, 0x4c / 255.0f};
    expect4("color-three-after-four current", GL_CURRENT_COLOR, want);
    close_context(ctx);
}

/* The same for texture coordinates: glTexCoord2f after glTexCoord4f
 * after glTexCoord2f keeps the last r and q; so for a unit's. */
static void texcoord_two_after_four(void)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    glVertex3f(0.5f, 0.5f, 0.0f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glTexCoord2f(0.5f, 0.6f);
    glTexCoord4f(0.7f, 0.8f, 0.9f, 2.0f);
    glMultiTexCoord4f(GL_TEXTURE1, 0.1f, 0.2f, 0.3f, 0.4f);
    glMultiTexCoord1f(GL_TEXTURE1, 0.5f);
    glMultiTexCoord3f(GL_TEXTURE1, 0.7f, 0.8f, 0.9f);
    glBegin(GL_POINTS);
    glTexCoord2f(0.25f, 0.5f);
    glMultiTexCoord1f(GL_TEXTURE1, 0.75f);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    static const float unit0[4] = {0.25f, 0.5f, 0.9f, 2.0f}, unit1[4] = {0.75f, 0.8f, 0.9f, 1.0f};
    expect4("texcoord-two-after-four unit 0", GL_CURRENT_TEXTURE_COORDS, unit0);
    glActiveTexture(GL_TEXTURE1);
    expect4("texcoord-two-after-four unit 1", GL_CURRENT_TEXTURE_COORDS, unit1);
    close_context(ctx);
}

/* Lit, with colour material: the material takes Mesa's current colour,
 * alpha .3 here, in the block (litgl lights it) and after it.  A glEnable
 * between flushes Mesa's vertex: then GL's alpha 1. */
static void lit_color_material(bool flush_between)
{
    OSMesaContext ctx = open_context();
    if (!ctx)
        return;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_POINTS);
    glColor4f(0.2f, 0.4f, 0.6f, 1.0f);
    glColor3f(0.6f, 0.4f, 0.3f);
    glColor4f(0.2f, 0.6f, 0.6f, 0.3f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    if (flush_between)
        glEnable(GL_BLEND);
    glBegin(GL_POINTS);
    glColor3f(0.25f, 0.5f, 0.75f);
    glNormal3f(0, 0, 1);
    glVertex2f(0.0625f, 0.0625f);
    glEnd();
    glFinish();
    const unsigned char *p = pixels + (8 * 16 + 8) * 4;
    unsigned char want = flush_between ? 0xff : 0x4c;
    const char *name = flush_between ? "lit-color-material flushed" : "lit-color-material";
    printf("%s %s pixel alpha\n", p[3] == want ? "ok" : "FAIL", name);
    if (p[3] != want) {
        failures++;
        fprintf(stderr, "  alpha %02x, Mesa %02x\n", p[3], want);
    }
    float m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    bool ok = fabsf(m[3] - (flush_between ? 1.0f : 0.3f)) < 1e-4f && fabsf(m[2] - 0.75f) < 1e-4f;
    printf("%s %s diffuse\n", ok ? "ok" : "FAIL", name);
    if (!ok) {
        failures++;
        fprintf(stderr, "  diffuse %g %g %g %g\n", m[0], m[1], m[2], m[3]);
    }
    close_context(ctx);
}

int main(void)
{
    color_three_after_four();
    texcoord_two_after_four();
    lit_color_material(false);
    lit_color_material(true);
    return failures ? 1 : 0;
}
