/* LITGL_SPECULAR through GL (litgl.h, README "Specular model"): the
 * environment variable and litglParameteri select the model, a lit vertex
 * gets Phong's hand-computed colour through every path, and nothing the
 * program can observe of GL's state changes.  Mesa has no Phong: with
 * LITGL_BYPASS the same vertex is Mesa's own Blinn colour.
 *
 * Run by meson once with LITGL_SPECULAR unset (argv[1] "blinn") and once
 * with LITGL_SPECULAR=phong (argv[1] "phong"). */
#include <GL/litgl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"

/* The vertex of tests/light/test_phong.c case_infinite: n = (0,0,1),
 * directional light along (1,0,1), infinite viewer, shininess 3, light
 * specular 0.8 x material specular 0.5, everything else black.
 * Phong: r.v = 1/sqrt2, 0.4 x 2^-1.5.  Blinn: n.H = cos 22.5 degrees. */
#define PHONG_VALUE (0.4 * 0.35355339059327376220)
#define BLINN_VALUE (0.4 * 0.92387953251128675613 * 0.92387953251128675613 * 0.92387953251128675613)

static void set_state(void)
{
    static const float black[4] = {0, 0, 0, 1}, lspec[4] = {0.8f, 0.8f, 0.8f, 1}, mspec[4] = {0.5f, 0.5f, 0.5f, 1};
    static const float dir[4] = {1, 0, 1, 0};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, lspec);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 3);
}

enum how { IMMEDIATE, ARRAYS, LIST };

static GLuint list;

static void draw_point(enum how how)
{
    static const float pos[3] = {0.3f, -0.2f, -4}, nrm[3] = {0, 0, 1};
    switch (how) {
    case IMMEDIATE:
        glBegin(GL_POINTS);
        glNormal3fv(nrm);
        glVertex3fv(pos);
        glEnd();
        break;
    case ARRAYS:
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glNormalPointer(GL_FLOAT, 0, nrm);
        glDrawArrays(GL_POINTS, 0, 1);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_NORMAL_ARRAY);
        break;
    case LIST:
        glCallList(list);
        break;
    }
}

/* The red channel of the point, fed back; -1 when no point came back. */
static double point_colour(enum how how)
{
    GLfloat buf[64];
    glFeedbackBuffer(64, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    draw_point(how);
    GLint n = glRenderMode(GL_RENDER);
    if (n < 8 || buf[0] != GL_POINT_TOKEN)
        return -1;
    return buf[4];
}

static const char *const how_names[] = {"immediate", "arrays", "display list"};

static void check_colour_upto(const char *model, double want, enum how last)
{
    for (int how = IMMEDIATE; how <= (int)last; how++) {
        double got = point_colour((enum how)how);
        T_CHECK(fabs(got - want) <= 1.0 / 255, "%s, %s: red %.5f, expected %.5f", model, how_names[how], got, want);
    }
}

static void check_colour(const char *model, double want)
{
    check_colour_upto(model, want, LIST);
}

/* Everything of GL's lighting state a program can read back. */
typedef struct gl_snapshot {
    float light[8][7][4], material[2][5][4], model_ambient[4];
    GLint ints[6];
    GLboolean enables[3];
} gl_snapshot;

static void snapshot(gl_snapshot *s)
{
    static const GLenum lp[7] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                 GL_SPOT_EXPONENT, GL_SPOT_CUTOFF};
    static const GLenum mp[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};
    memset(s, 0, sizeof *s);
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 7; k++)
            glGetLightfv(GL_LIGHT0 + (GLenum)i, lp[k], s->light[i][k]);
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < 5; k++)
            glGetMaterialfv(f ? GL_BACK : GL_FRONT, mp[k], s->material[f][k]);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, s->model_ambient);
    static const GLenum ip[6] = {GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL,
                                 GL_SHADE_MODEL, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER};
    for (int k = 0; k < 6; k++)
        glGetIntegerv(ip[k], &s->ints[k]);
    s->enables[0] = glIsEnabled(GL_LIGHTING);
    s->enables[1] = glIsEnabled(GL_LIGHT0);
    s->enables[2] = glIsEnabled(GL_COLOR_MATERIAL);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_phong blinn|phong (the model LITGL_SPECULAR selects)\n");
        return 2;
    }
    bool env_phong = strcmp(argv[1], "phong") == 0;
    void *ctx = t_context_open(16, 16);
    GLint model = 0;
    litglGetIntegerv(LITGL_SPECULAR, &model);
    T_CHECK(model == (env_phong ? LITGL_PHONG : LITGL_BLINN), "LITGL_SPECULAR: litgl says 0x%x", model);

    set_state();
    /* The list is compiled under the model of the environment and replayed
     * under both: lighting happens at execution. */
    static const float pos[3] = {0.3f, -0.2f, -4}, nrm[3] = {0, 0, 1};
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_POINTS);
    glNormal3fv(nrm);
    glVertex3fv(pos);
    glEnd();
    glEndList();
    check_colour(env_phong ? "phong (environment)" : "blinn (default)", env_phong ? PHONG_VALUE : BLINN_VALUE);

    gl_snapshot before, after;
    snapshot(&before);
    litglParameteri(LITGL_SPECULAR, LITGL_PHONG);
    T_CHECK(glGetError() == GL_NO_ERROR, "litglParameteri(LITGL_SPECULAR, LITGL_PHONG): no error");
    litglGetIntegerv(LITGL_SPECULAR, &model);
    T_CHECK(model == LITGL_PHONG, "reads back LITGL_PHONG, got 0x%x", model);
    check_colour("phong", PHONG_VALUE);
    snapshot(&after);
    T_CHECK(memcmp(&before, &after, sizeof before) == 0, "GL's lighting state reads back unchanged under Phong");

    /* Bad values: GL_INVALID_ENUM, the model unchanged. */
    litglParameteri(LITGL_SPECULAR, LITGL_FAST);
    T_CHECK(glGetError() == GL_INVALID_ENUM, "litglParameteri(LITGL_SPECULAR, LITGL_FAST): GL_INVALID_ENUM");
    litglParameteri(LITGL_SPECULAR, GL_TRUE);
    T_CHECK(glGetError() == GL_INVALID_ENUM, "litglParameteri(LITGL_SPECULAR, GL_TRUE): GL_INVALID_ENUM");
    litglGetIntegerv(LITGL_SPECULAR, &model);
    T_CHECK(model == LITGL_PHONG, "a bad value leaves the model, got 0x%x", model);
    check_colour("phong after bad values", PHONG_VALUE);
    /* The float entry points take the enum values as the other controls. */
    GLfloat fmodel = 0;
    litglGetFloatv(LITGL_SPECULAR, &fmodel);
    T_CHECK(fmodel == (GLfloat)LITGL_PHONG, "litglGetFloatv reads LITGL_PHONG, got %g", fmodel);
    litglParameterf(LITGL_SPECULAR, (GLfloat)LITGL_BLINN);
    litglGetIntegerv(LITGL_SPECULAR, &model);
    T_CHECK(model == LITGL_BLINN && glGetError() == GL_NO_ERROR, "litglParameterf(LITGL_SPECULAR, LITGL_BLINN)");
    litglParameteri(LITGL_SPECULAR, LITGL_PHONG);

    /* Mesa's own lighting is Blinn whatever litgl's model (litgl's lists
     * are litgl's: under bypass only the immediate and array draws). */
    litglParameteri(LITGL_BYPASS, GL_TRUE);
    check_colour_upto("bypass (Mesa's lighting) with phong selected", BLINN_VALUE, ARRAYS);
    litglParameteri(LITGL_BYPASS, GL_FALSE);

    /* glPushAttrib/glPopAttrib do not carry litgl's control. */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    litglParameteri(LITGL_SPECULAR, LITGL_BLINN);
    glPopAttrib();
    litglGetIntegerv(LITGL_SPECULAR, &model);
    T_CHECK(model == LITGL_BLINN, "glPopAttrib leaves litgl's model, got 0x%x", model);
    check_colour("blinn", BLINN_VALUE);
    snapshot(&after);
    T_CHECK(memcmp(&before, &after, sizeof before) == 0, "GL's lighting state reads back unchanged under Blinn");
    T_CHECK(glGetError() == GL_NO_ERROR, "no error left");

    t_context_close(ctx);
    printf("test_phong (%s): %s\n", argv[1], t_failures ? "FAILED" : "ok");
    return t_failures ? 1 : 0;
}
