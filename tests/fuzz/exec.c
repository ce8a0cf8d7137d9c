/* The executor: runs a call sequence on the current GL context and writes
 * what it observes, or prints the same sequence as a C program (the
 * reproducer the minimizer hands over).  Every operation is written once,
 * in RUN(code, format, ...): the code runs it, the format prints it. */
#define GL_GLEXT_PROTOTYPES
#include "exec_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

GLfloat fz_feedback[FZ_FEEDBACK_MAX];
GLuint fz_select[FZ_SELECT_MAX];

static void run_queries(fz_x *x, const fz_call *c)
{
    switch (c->op) {
    case OP_GETERROR:
        RUN(fz_observe_error(x, glGetError()), "fz_show_error(%d, glGetError())", x->idx);
        break;
    case OP_GETINTEGER: {
        GLint v[16];
        RUN((fz_fill_i(v), glGetIntegerv(U(0), v), fz_observe_i(x, v, 16)),
            "{ GLint v[16]; fz_fill_i(v); glGetIntegerv(%s, v); fz_show_i(%d, v, 16); }", fz_u(c, 0), x->idx);
        break;
    }
    case OP_GETFLOAT: {
        GLfloat v[16];
        RUN((fz_fill_f(v), glGetFloatv(U(0), v), fz_observe_f(x, v, 16)),
            "{ GLfloat v[16]; fz_fill_f(v); glGetFloatv(%s, v); fz_show_f(%d, v, 16); }", fz_u(c, 0), x->idx);
        break;
    }
    case OP_GETBOOLEAN: {
        GLboolean b[16];
        GLint v[16];
        RUN((memset(b, 7, sizeof b), glGetBooleanv(U(0), b), fz_bools(v, b), fz_observe_i(x, v, 16)),
            "{ GLboolean b[16]; GLint v[16]; memset(b, 7, sizeof b); glGetBooleanv(%s, b); fz_bools(v, b); "
            "fz_show_i(%d, v, 16); }",
            fz_u(c, 0), x->idx);
        break;
    }
    case OP_ISENABLED: {
        GLint v;
        RUN((v = glIsEnabled(U(0)), fz_observe_i(x, &v, 1)), "fz_show_int(%d, glIsEnabled(%s))", x->idx, fz_u(c, 0));
        break;
    }
    case OP_ISLIST: {
        GLint v;
        RUN((v = glIsList((GLuint)I(0)), fz_observe_i(x, &v, 1)), "fz_show_int(%d, glIsList(%s))", x->idx, fz_i(c, 0));
        break;
    }
    case OP_GETLIGHTFV:
    case OP_GETMATERIALFV: {
        GLfloat v[16];
        const char *fn = c->op == OP_GETLIGHTFV ? "glGetLightfv" : "glGetMaterialfv";
        RUN((fz_fill_f(v), (c->op == OP_GETLIGHTFV ? glGetLightfv : glGetMaterialfv)(U(0), U(1), v),
             fz_observe_f(x, v, 16)),
            "{ GLfloat v[16]; fz_fill_f(v); %s(%s, %s, v); fz_show_f(%d, v, 16); }", fn, fz_u(c, 0), fz_u(c, 1),
            x->idx);
        break;
    }
    case OP_GETLIGHTIV:
    case OP_GETMATERIALIV: {
        GLint v[16];
        const char *fn = c->op == OP_GETLIGHTIV ? "glGetLightiv" : "glGetMaterialiv";
        RUN((fz_fill_i(v), (c->op == OP_GETLIGHTIV ? glGetLightiv : glGetMaterialiv)(U(0), U(1), v),
             fz_observe_i(x, v, 16)),
            "{ GLint v[16]; fz_fill_i(v); %s(%s, %s, v); fz_show_i(%d, v, 16); }", fn, fz_u(c, 0), fz_u(c, 1),
            x->idx);
        break;
    }
    }
}

static void run_state(fz_x *x, const fz_call *c)
{
    switch (c->op) {
    case OP_ENABLE:
        RUN(glEnable(U(0)), "glEnable(%s)", fz_u(c, 0));
        break;
    case OP_DISABLE:
        RUN(glDisable(U(0)), "glDisable(%s)", fz_u(c, 0));
        break;
    case OP_LIGHTFV:
    case OP_LIGHTMODELFV:
    case OP_MATERIALFV: {
        const GLfloat v[4] = {F(0), F(1), F(2), F(3)};
        if (c->op == OP_LIGHTFV)
            RUN(glLightfv(U(0), U(1), v), "{ static const GLfloat v[4] = {%s}; glLightfv(%s, %s, v); }",
                fz_floats(c, 0, 4), fz_u(c, 0), fz_u(c, 1));
        else if (c->op == OP_MATERIALFV)
            RUN(glMaterialfv(U(0), U(1), v), "{ static const GLfloat v[4] = {%s}; glMaterialfv(%s, %s, v); }",
                fz_floats(c, 0, 4), fz_u(c, 0), fz_u(c, 1));
        else
            RUN(glLightModelfv(U(0), v), "{ static const GLfloat v[4] = {%s}; glLightModelfv(%s, v); }",
                fz_floats(c, 0, 4), fz_u(c, 0));
        break;
    }
    case OP_LIGHTF:
        RUN(glLightf(U(0), U(1), F(0)), "glLightf(%s, %s, %s)", fz_u(c, 0), fz_u(c, 1), fz_f(c, 0));
        break;
    case OP_LIGHTI:
        RUN(glLighti(U(0), U(1), I(2)), "glLighti(%s, %s, %s)", fz_u(c, 0), fz_u(c, 1), fz_i(c, 2));
        break;
    case OP_LIGHTMODELI:
        RUN(glLightModeli(U(0), I(1)), "glLightModeli(%s, %s)", fz_u(c, 0), fz_i(c, 1));
        break;
    case OP_MATERIALF:
        RUN(glMaterialf(U(0), U(1), F(0)), "glMaterialf(%s, %s, %s)", fz_u(c, 0), fz_u(c, 1), fz_f(c, 0));
        break;
    case OP_COLORMATERIAL:
        RUN(glColorMaterial(U(0), U(1)), "glColorMaterial(%s, %s)", fz_u(c, 0), fz_u(c, 1));
        break;
    case OP_SHADEMODEL:
        RUN(glShadeModel(U(0)), "glShadeModel(%s)", fz_u(c, 0));
        break;
    case OP_CULLFACE:
        RUN(glCullFace(U(0)), "glCullFace(%s)", fz_u(c, 0));
        break;
    case OP_FRONTFACE:
        RUN(glFrontFace(U(0)), "glFrontFace(%s)", fz_u(c, 0));
        break;
    case OP_POLYGONMODE:
        RUN(glPolygonMode(U(0), U(1)), "glPolygonMode(%s, %s)", fz_u(c, 0), fz_u(c, 1));
        break;
    case OP_POINTSIZE:
        RUN(glPointSize(F(0)), "glPointSize(%s)", fz_f(c, 0));
        break;
    case OP_LINEWIDTH:
        RUN(glLineWidth(F(0)), "glLineWidth(%s)", fz_f(c, 0));
        break;
    case OP_VIEWPORT:
        RUN(glViewport(I(0), I(1), I(2), I(3)), "glViewport(%s, %s, %s, %s)", fz_i(c, 0), fz_i(c, 1), fz_i(c, 2),
            fz_i(c, 3));
        break;
    case OP_SCISSOR:
        RUN(glScissor(I(0), I(1), I(2), I(3)), "glScissor(%s, %s, %s, %s)", fz_i(c, 0), fz_i(c, 1), fz_i(c, 2),
            fz_i(c, 3));
        break;
    case OP_CLEARCOLOR:
        RUN(glClearColor(F(0), F(1), F(2), F(3)), "glClearColor(%s)", fz_floats(c, 0, 4));
        break;
    case OP_CLEAR:
        RUN(glClear((GLbitfield)c->i[0]), "glClear(%s)", fz_u(c, 0));
        break;
    case OP_DEPTHFUNC:
        RUN(glDepthFunc(U(0)), "glDepthFunc(%s)", fz_u(c, 0));
        break;
    case OP_DEPTHRANGE:
        RUN(glDepthRange(D(0), D(1)), "glDepthRange(%s, %s)", fz_d(c, 0), fz_d(c, 1));
        break;
    }
}

static void run_matrix(fz_x *x, const fz_call *c)
{
    GLfloat m[16];
    GLdouble md[16];
    for (int k = 0; k < 16; k++) {
        m[k] = F(k);
        md[k] = D(k);
    }
    switch (c->op) {
    case OP_MATRIXMODE:
        RUN(glMatrixMode(U(0)), "glMatrixMode(%s)", fz_u(c, 0));
        break;
    case OP_LOADIDENTITY:
        RUN(glLoadIdentity(), "glLoadIdentity()");
        break;
    case OP_PUSHMATRIX:
        RUN(glPushMatrix(), "glPushMatrix()");
        break;
    case OP_POPMATRIX:
        RUN(glPopMatrix(), "glPopMatrix()");
        break;
    case OP_ROTATEF:
        RUN(glRotatef(F(0), F(1), F(2), F(3)), "glRotatef(%s)", fz_floats(c, 0, 4));
        break;
    case OP_TRANSLATEF:
        RUN(glTranslatef(F(0), F(1), F(2)), "glTranslatef(%s)", fz_floats(c, 0, 3));
        break;
    case OP_SCALEF:
        RUN(glScalef(F(0), F(1), F(2)), "glScalef(%s)", fz_floats(c, 0, 3));
        break;
    case OP_LOADMATRIXF:
        RUN(glLoadMatrixf(m), "{ static const GLfloat m[16] = {%s}; glLoadMatrixf(m); }", fz_floats(c, 0, 16));
        break;
    case OP_LOADTRANSPOSEF:
        RUN(glLoadTransposeMatrixf(m), "{ static const GLfloat m[16] = {%s}; glLoadTransposeMatrixf(m); }",
            fz_floats(c, 0, 16));
        break;
    case OP_MULTMATRIXD:
        RUN(glMultMatrixd(md), "{ static const GLdouble m[16] = {%s}; glMultMatrixd(m); }", fz_doubles(c, 0, 16));
        break;
    case OP_ORTHO:
        RUN(glOrtho(D(0), D(1), D(2), D(3), D(4), D(5)), "glOrtho(%s)", fz_doubles(c, 0, 6));
        break;
    case OP_FRUSTUM:
        RUN(glFrustum(D(0), D(1), D(2), D(3), D(4), D(5)), "glFrustum(%s)", fz_doubles(c, 0, 6));
        break;
    }
}

static void run_immediate(fz_x *x, const fz_call *c)
{
    switch (c->op) {
    case OP_BEGIN:
        RUN(glBegin(U(0)), "glBegin(%s)", fz_u(c, 0));
        break;
    case OP_END:
        RUN(glEnd(), "glEnd()");
        break;
    case OP_VERTEX2F:
        RUN(glVertex2f(F(0), F(1)), "glVertex2f(%s)", fz_floats(c, 0, 2));
        break;
    case OP_VERTEX3F:
        RUN(glVertex3f(F(0), F(1), F(2)), "glVertex3f(%s)", fz_floats(c, 0, 3));
        break;
    case OP_VERTEX4F:
        RUN(glVertex4f(F(0), F(1), F(2), F(3)), "glVertex4f(%s)", fz_floats(c, 0, 4));
        break;
    case OP_VERTEX3D:
        RUN(glVertex3d(D(0), D(1), D(2)), "glVertex3d(%s)", fz_doubles(c, 0, 3));
        break;
    case OP_VERTEX2I:
        RUN(glVertex2i(I(0), I(1)), "glVertex2i(%s, %s)", fz_i(c, 0), fz_i(c, 1));
        break;
    case OP_VERTEX3S:
        RUN(glVertex3s((GLshort)I(0), (GLshort)I(1), (GLshort)I(2)), "glVertex3s(%s, %s, %s)", fz_i(c, 0),
            fz_i(c, 1), fz_i(c, 2));
        break;
    case OP_NORMAL3F:
        RUN(glNormal3f(F(0), F(1), F(2)), "glNormal3f(%s)", fz_floats(c, 0, 3));
        break;
    case OP_NORMAL3B:
        RUN(glNormal3b((GLbyte)I(0), (GLbyte)I(1), (GLbyte)I(2)), "glNormal3b(%s, %s, %s)", fz_i(c, 0), fz_i(c, 1),
            fz_i(c, 2));
        break;
    case OP_NORMAL3S:
        RUN(glNormal3s((GLshort)I(0), (GLshort)I(1), (GLshort)I(2)), "glNormal3s(%s, %s, %s)", fz_i(c, 0),
            fz_i(c, 1), fz_i(c, 2));
        break;
    case OP_COLOR3F:
        RUN(glColor3f(F(0), F(1), F(2)), "glColor3f(%s)", fz_floats(c, 0, 3));
        break;
    case OP_COLOR4F:
        RUN(glColor4f(F(0), F(1), F(2), F(3)), "glColor4f(%s)", fz_floats(c, 0, 4));
        break;
    case OP_COLOR4UB:
        RUN(glColor4ub((GLubyte)I(0), (GLubyte)I(1), (GLubyte)I(2), (GLubyte)I(3)), "glColor4ub(%s, %s, %s, %s)",
            fz_i(c, 0), fz_i(c, 1), fz_i(c, 2), fz_i(c, 3));
        break;
    case OP_COLOR3US:
        RUN(glColor3us((GLushort)I(0), (GLushort)I(1), (GLushort)I(2)), "glColor3us(%s, %s, %s)", fz_i(c, 0),
            fz_i(c, 1), fz_i(c, 2));
        break;
    case OP_COLOR4B:
        RUN(glColor4b((GLbyte)I(0), (GLbyte)I(1), (GLbyte)I(2), (GLbyte)I(3)), "glColor4b(%s, %s, %s, %s)",
            fz_i(c, 0), fz_i(c, 1), fz_i(c, 2), fz_i(c, 3));
        break;
    case OP_SECCOLOR3F:
        RUN(glSecondaryColor3f(F(0), F(1), F(2)), "glSecondaryColor3f(%s)", fz_floats(c, 0, 3));
        break;
    case OP_TEXCOORD2F:
        RUN(glTexCoord2f(F(0), F(1)), "glTexCoord2f(%s)", fz_floats(c, 0, 2));
        break;
    case OP_MULTITEXCOORD2F:
        RUN(glMultiTexCoord2f(U(0), F(0), F(1)), "glMultiTexCoord2f(%s, %s)", fz_u(c, 0), fz_floats(c, 0, 2));
        break;
    case OP_FOGCOORDF:
        RUN(glFogCoordf(F(0)), "glFogCoordf(%s)", fz_f(c, 0));
        break;
    case OP_EDGEFLAG:
        RUN(glEdgeFlag((GLboolean)I(0)), "glEdgeFlag(%s)", fz_i(c, 0));
        break;
    case OP_RASTERPOS3F:
        RUN(glRasterPos3f(F(0), F(1), F(2)), "glRasterPos3f(%s)", fz_floats(c, 0, 3));
        break;
    case OP_RECTF:
        RUN(glRectf(F(0), F(1), F(2), F(3)), "glRectf(%s)", fz_floats(c, 0, 4));
        break;
    }
}

void fz_run_call(fz_x *x, const fz_call *c)
{
    if (c->op <= OP_ISLIST)
        run_queries(x, c);
    else if (c->op <= OP_SCISSOR)
        run_state(x, c);
    else if (c->op <= OP_FRUSTUM)
        run_matrix(x, c);
    else if (c->op <= OP_RECTF)
        run_immediate(x, c);
    else if (c->op <= OP_COPYBUFFERSUB)
        fz_run_arrays(x, c);
    else
        fz_run_lists_eval(x, c);
}
