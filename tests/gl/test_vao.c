/* Vertex array objects (issue 15, src/api/vao.c): the arrays litgl lights
 * from are those of the object bound, as Mesa's are; and generic attribute
 * 0 standing for the position (glArrayElement, integer arrays).  Lit draws after
 * glBindVertexArray between objects whose arrays differ (positions,
 * normals, colours with GL_COLOR_MATERIAL, element buffers, enables made
 * with glEnable as Mesa allows), after deleting the bound object, and
 * with object 0's client arrays; pixels compared with Mesa's lighting
 * (LITGL_BYPASS) within a level. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "dlist_compare.h"

/* A fan of 8 triangles around the centre, its normals tilted by `tilt`. */
enum { FAN = 8, VERTS = FAN + 2 };

static void fan(float *pos, float *nrm, float *col, float radius, float tilt, float shade)
{
    for (int i = 0; i < VERTS; i++) {
        float a = i == 0 ? 0.0f : 6.2831853f * (float)(i - 1) / FAN;
        float r = i == 0 ? 0.0f : radius;
        pos[3 * i] = r * __builtin_cosf(a);
        pos[3 * i + 1] = r * __builtin_sinf(a);
        pos[3 * i + 2] = 0;
        nrm[3 * i] = tilt * __builtin_cosf(a);
        nrm[3 * i + 1] = tilt * __builtin_sinf(a);
        nrm[3 * i + 2] = 1;
        col[4 * i] = shade;
        col[4 * i + 1] = 1 - shade;
        col[4 * i + 2] = 0.5f * (float)i / VERTS;
        col[4 * i + 3] = 1;
    }
}

static void lights(void)
{
    static const GLfloat pos[4] = {0.4f, 0.3f, 1, 0}, diffuse[4] = {0.9f, 0.8f, 0.7f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

/* One object's arrays in a buffer: positions, normals, colours. */
static GLuint fill_buffer(float radius, float tilt, float shade)
{
    float data[VERTS * 10];
    fan(data, data + 3 * VERTS, data + 6 * VERTS, radius, tilt, shade);
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
    return b;
}

static void point_at_buffer(bool colors)
{
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    glNormalPointer(GL_FLOAT, 0, (const void *)(sizeof(float) * 3 * VERTS));
    glColorPointer(4, GL_FLOAT, 0, (const void *)(sizeof(float) * 6 * VERTS));
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnable(GL_NORMAL_ARRAY); /* Mesa takes a client array through glEnable */
    if (colors)
        glEnableClientState(GL_COLOR_ARRAY);
}

static const GLubyte fan_indices[VERTS] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 1};

static void draw_at(float x, float y, bool indexed)
{
    glPushMatrix();
    glTranslatef(x, y, 0);
    if (indexed)
        glDrawElements(GL_TRIANGLE_FAN, VERTS, GL_UNSIGNED_BYTE, (const void *)0);
    else
        glDrawArrays(GL_TRIANGLE_FAN, 0, VERTS);
    glPopMatrix();
}

/* Object 0's arrays: client memory, another fan. */
static float client[VERTS * 10];

static void scenario(dc_result *r, bool delete_bound)
{
    lights();
    GLuint vao[2];
    glGenVertexArrays(2, vao);
    GLuint elements;
    glGenBuffers(1, &elements);
    /* Object A: colours off, drawn with its element buffer. */
    glBindVertexArray(vao[0]);
    fill_buffer(0.45f, 0.2f, 0.2f);
    point_at_buffer(false);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof fan_indices, fan_indices, GL_STATIC_DRAW);
    /* Object B: colours through GL_COLOR_MATERIAL, normals tilted the other way. */
    glBindVertexArray(vao[1]);
    fill_buffer(0.4f, -0.8f, 0.9f);
    point_at_buffer(true);
    /* Object 0: client arrays. */
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    fan(client, client + 3 * VERTS, client + 6 * VERTS, 0.3f, 0.5f, 0.5f);
    glVertexPointer(3, GL_FLOAT, 0, client);
    glNormalPointer(GL_FLOAT, 0, client + 3 * VERTS);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    dc_error(r, "set-up");

    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Mesa 22.3 takes the current colour into the material at the next
     * glColor, not at glEnable(GL_COLOR_MATERIAL) (lighting.md); and the
     * current colour after a draw from a colour array is the array's, in
     * Mesa.  So a glColor after the glEnable and before each draw. */
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.6f, 0.6f, 0.9f);
    glBindVertexArray(vao[0]);
    draw_at(-0.5f, 0.5f, true);
    glBindVertexArray(vao[1]);
    draw_at(0.5f, 0.5f, false);
    glBindVertexArray(0);
    glColor3f(0.9f, 0.6f, 0.3f);
    draw_at(-0.5f, -0.5f, false);
    glColor3f(0.6f, 0.6f, 0.9f);
    glBindVertexArray(vao[0]);
    if (delete_bound) /* object 0's arrays are bound again */
        glDeleteVertexArrays(1, &vao[0]);
    draw_at(0.5f, -0.5f, !delete_bound);
    /* glBegin/glEnd with an object bound: litgl's buffered vertices are
     * client arrays too. */
    glBindVertexArray(vao[1]);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.3f, 0, 1);
    glColor3f(0.2f, 0.9f, 0.4f);
    glVertex2f(-0.2f, -0.2f);
    glVertex2f(0.2f, -0.2f);
    glNormal3f(0, -0.5f, 1);
    glVertex2f(0, 0.25f);
    glEnd();
    dc_error(r, "draws");
    dc_image(r, "pixel");
    GLint bound = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &bound);
    dc_put(r, "bound at the end", bound);
}

/* Generic attribute 0 as the position (Mesa's compatibility context
 * aliases it to the vertex array): glArrayElement inside a lit
 * glBegin/glEnd takes it, and an integer one (glVertexAttribIPointer)
 * draws nothing in Mesa, lit or not. */
static void generic0(dc_result *r)
{
    lights();
    fan(client, client + 3 * VERTS, client + 6 * VERTS, 0.7f, 0.4f, 0.3f);
    glNormalPointer(GL_FLOAT, 0, client + 3 * VERTS);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, client);
    glEnableVertexAttribArray(0);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.8f, 0.7f, 0.2f);
    glBegin(GL_TRIANGLE_FAN);
    for (int i = 0; i < VERTS; i++)
        glArrayElement(fan_indices[i]);
    glEnd();
    dc_error(r, "glArrayElement of generic attribute 0");
    dc_image(r, "pixel");
    static const GLint ints[4] = {0, 0, 1, 1};
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(4);
    glVertexAttribIPointer(0, 2, GL_INT, 0, ints);
    glDrawArrays(GL_POINTS, 0, 2);
    glBegin(GL_POINTS);
    glArrayElement(1);
    glEnd();
    dc_error(r, "integer generic attribute 0");
    dc_image(r, "pixel");
}

static void s_switch(dc_result *r) { scenario(r, false); }
static void s_delete(dc_result *r) { scenario(r, true); }

#define OFFSET(floats) ((GLintptr)(sizeof(float) * (floats)))

/* The direct-state-access commands on an object's arrays (Mesa 22.3's
 * compatibility context has both EXT_ and ARB_direct_state_access):
 * litgl's arrays follow them, for the object bound and for others. */
static void dsa(dc_result *r)
{
    lights();
    GLuint vao[3], elements;
    glGenVertexArrays(2, vao);
    glCreateVertexArrays(1, &vao[2]);
    glGenBuffers(1, &elements);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof fan_indices, fan_indices, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    GLuint a = fill_buffer(0.45f, 0.2f, 0.2f), b = fill_buffer(0.4f, -0.8f, 0.9f), g = fill_buffer(0.35f, 0.6f, 0.4f);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    /* object A set up while object 0 is bound */
    glBindVertexArray(vao[0]);
    glBindVertexArray(0);
    glVertexArrayVertexOffsetEXT(vao[0], a, 3, GL_FLOAT, 0, 0);
    glVertexArrayNormalOffsetEXT(vao[0], a, GL_FLOAT, 0, OFFSET(3 * VERTS));
    glEnableVertexArrayEXT(vao[0], GL_VERTEX_ARRAY);
    glEnableVertexArrayEXT(vao[0], GL_NORMAL_ARRAY);
    glVertexArrayElementBuffer(vao[0], elements);
    /* object B changed while bound */
    glBindVertexArray(vao[1]);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    point_at_buffer(false);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexArrayColorOffsetEXT(vao[1], b, 4, GL_FLOAT, 0, OFFSET(6 * VERTS));
    glEnableVertexArrayEXT(vao[1], GL_COLOR_ARRAY);
    glVertexArrayNormalOffsetEXT(vao[1], a, GL_FLOAT, 0, OFFSET(3 * VERTS));
    /* object G: generic attribute 0 through a vertex buffer binding */
    glVertexArrayVertexBuffer(vao[2], 2, g, OFFSET(3), 3 * sizeof(float));
    glVertexArrayAttribFormat(vao[2], 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao[2], 0, 2);
    glEnableVertexArrayAttrib(vao[2], 0);
    glVertexArrayNormalOffsetEXT(vao[2], g, GL_FLOAT, 0, OFFSET(3 * VERTS + 3));
    glEnableVertexArrayEXT(vao[2], GL_NORMAL_ARRAY);
    dc_error(r, "set-up");

    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.6f, 0.6f, 0.9f);
    glBindVertexArray(vao[0]);
    draw_at(-0.5f, 0.5f, true);
    glBindVertexArray(vao[1]);
    draw_at(0.5f, 0.5f, false);
    glColor3f(0.9f, 0.6f, 0.3f);
    glBindVertexArray(vao[2]);
    glDrawArrays(GL_TRIANGLE_FAN, 0, VERTS - 1);
    /* the bound object's arrays turned off through DSA: nothing drawn */
    glBindVertexArray(vao[0]);
    glDisableVertexArrayEXT(vao[0], GL_VERTEX_ARRAY);
    draw_at(0.5f, -0.5f, true);
    dc_error(r, "draws");
    dc_image(r, "pixel");
}

/* glPopClientAttrib puts back the object bound at the push and its
 * arrays; glPushClientAttribDefaultEXT pushes and sets GL's defaults. */
static void pop_client(dc_result *r)
{
    lights();
    GLuint vao[3];
    glGenVertexArrays(3, vao);
    glBindVertexArray(vao[0]);
    fill_buffer(0.45f, 0.2f, 0.2f);
    point_at_buffer(false);
    glBindVertexArray(vao[1]);
    GLuint b = fill_buffer(0.4f, -0.8f, 0.9f);
    point_at_buffer(true);
    glBindVertexArray(vao[2]);
    fill_buffer(0.3f, 0.5f, 0.6f);
    point_at_buffer(false);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.6f, 0.6f, 0.9f);

    glBindVertexArray(vao[0]);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindVertexArray(vao[1]);
    glPopClientAttrib(); /* object A again */
    draw_at(-0.5f, 0.5f, false);
    glBindVertexArray(vao[1]);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_NORMAL_ARRAY);
    glBindVertexArray(vao[0]);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)OFFSET(3 * VERTS)); /* A's changed */
    glPopClientAttrib(); /* object B again, its normals on */
    draw_at(0.5f, 0.5f, false);
    glBindVertexArray(vao[0]);
    draw_at(-0.5f, -0.5f, false);
    /* pushed object deleted before the pop */
    glBindVertexArray(vao[2]);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindVertexArray(vao[1]);
    glDeleteVertexArrays(1, &vao[2]);
    glPopClientAttrib();
    GLint bound = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &bound);
    dc_put(r, "bound after popping a deleted object", bound == (GLint)vao[1] ? 1 : bound == 0 ? 0 : -1);
    glColor3f(0.9f, 0.6f, 0.3f);
    draw_at(0.5f, -0.5f, false);
    /* defaults pushed: nothing drawn; popped: B's arrays */
    glBindVertexArray(vao[1]);
    glPushClientAttribDefaultEXT(GL_CLIENT_VERTEX_ARRAY_BIT);
    draw_at(0, 0, false);
    glPopClientAttrib();
    glPushMatrix();
    glScalef(0.4f, 0.4f, 1);
    draw_at(0, 0, false);
    glPopMatrix();
    dc_error(r, "draws");
    dc_image(r, "pixel");
}

int main(int argc, char **argv)
{
    dc_only = argc > 1 ? argv[1] : NULL;
    int bad = 0;
    bad += dc_compare("lit draws after glBindVertexArray", s_switch);
    bad += dc_compare("the bound object deleted", s_delete);
    bad += dc_compare("generic attribute 0 as the position", generic0);
    bad += dc_compare("direct state access", dsa);
    bad += dc_compare("glPopClientAttrib", pop_client);
    return bad ? 1 : 0;
}
