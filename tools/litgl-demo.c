/* litgl-demo: a window that shows litgl's lighting and what each mode
 * costs, live.
 *
 * A GLFW window with its usual (GLX or EGL) legacy context; litgl is
 * linked ahead of libGL, so every gl* call here and in tools/common goes
 * to litgl, which lights the vertices and hands them to the GL below.
 * Keys change the lighting state (tools/demo/controls.c); the title shows
 * the mode, the frame time and the vertex count.  --frames, --keys and
 * --screenshot run it as a script, for tests and for people without a
 * keyboard at hand.
 */
#include <GLFW/glfw3.h>

#include <GL/gl.h>
#include <GL/litgl.h>

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/image.h"
#include "common/options.h"
#include "common/scene.h"
#include "demo/demo.h"
#include "demo/view.h"

#define MAX_SIDE 16384
#define MAX_FRAMES 10000000
#define SCRIPT_DT (1.0 / 30.0) /* seconds a scripted frame stands for */
#define TITLE_PERIOD 0.25      /* seconds between title updates */

typedef struct options {
    tc_scene_kind scene;
    int width, height;
    long frames; /* 0: until the window closes */
    const char *keys;
    const char *screenshot;
    demo_mode mode;
    int tess; /* 0: the scene's default */
    const char *data;
} options;

/* Per lighting mode, what the frames drawn in it cost. */
typedef struct mode_totals {
    long frames;
    double draw_seconds, draw_min;
    long long submitted, lit;
} mode_totals;

typedef struct app {
    options opt;
    demo_state st;
    tc_scene scene;
    bool scene_loaded;
    demo_view view;
    GLFWwindow *window;
    demo_mode applied_mode;
    mode_totals totals[DEMO_MODE_COUNT];
    int shot_number;
    long gl_errors;
    /* since the last title update */
    long recent_frames;
    double recent_draw, recent_start;
    long long recent_lit, recent_submitted, recent_refined;
} app;

/* ---- command line ----------------------------------------------------- */

static void usage(FILE *f)
{
    static char keys[4096];
    demo_keys_help(keys, sizeof keys);
    fprintf(f,
        "usage: litgl-demo [options]\n"
        "A window showing litgl's fixed-function lighting, its terms and what each\n"
        "precision costs against Mesa's own lighting.\n"
        "\n"
        "  --scene teapots|sphere|bunny  what to draw (default teapots: the Red\n"
        "                                Book's 24 material teapots)\n"
        "  --size WxH                    window size in pixels (default 500x600)\n"
        "  --mode fast|float|double|mesa who lights at the start (default float)\n"
        "  --tess N                      teapots: subdivisions per patch side\n"
        "                                (default 14); sphere: stacks (default 32)\n"
        "  --frames N                    draw N frames, then exit\n"
        "  --keys KEYS                   press KEYS one per frame, the first before\n"
        "                                the first frame (frames default to one\n"
        "                                more than the keys)\n"
        "  --screenshot FILE             save the last frame to FILE (PNG)\n"
        "  --data DIR                    reference data directory (default\n"
        "                                $LITGL_DATA, else %s)\n"
        "  --help                        show this and exit\n"
        "\n"
        "Keys (in the window, or in --keys):\n"
        "%s"
        "\n"
        "The title shows the scene, who lights, the draw time (drawing and\n"
        "glFinish), the frame time, and how many vertices were submitted and\n"
        "how many litgl lit per frame.  At exit a summary per lighting mode is\n"
        "printed; LITGL_STATS=1 adds litgl's own totals.\n"
        "\n"
        "Exit status: 0 on success, 1 on a failure (no window, a GL error, an\n"
        "unwritable screenshot), 2 on a bad command line.\n",
        tc_default_data_dir(), keys);
}

static int bad_usage(const char *fmt, const char *arg)
{
    return tc_usage_error("litgl-demo", fmt, arg);
}

static int check_keys(const char *keys)
{
    for (const char *k = keys; *k; k++)
        if (!demo_key_known((unsigned char)*k)) {
            char one[2] = {*k, '\0'};
            return bad_usage("unknown key '%s' in --keys (see --help)", one);
        }
    return -1;
}

/* Options that take a value accept "--opt VALUE" and "--opt=VALUE".
 * Returns -1 to go on, else the exit status. */
static int parse_args(int argc, char **argv, options *o)
{
    *o = (options){.scene = TC_SCENE_TEAPOTS, .width = 500, .height = 600,
                   .mode = DEMO_FLOAT};
    static const char *const valued[] = {"--scene", "--size", "--mode", "--tess",
                                         "--frames", "--keys", "--screenshot", "--data",
                                         NULL};
    tc_args args;
    tc_args_init(&args, "litgl-demo", argc, argv, valued);
    int more;
    while ((more = tc_args_next(&args)) == 1) {
        const char *name = args.name, *value = args.value, *arg = args.arg;
        long n;
        if (strcmp(name, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(name, "--scene") == 0) {
            if (tc_scene_parse_kind(value, &o->scene))
                return bad_usage("unknown scene '%s' (teapots, sphere or bunny)", value);
        } else if (strcmp(name, "--size") == 0) {
            if (!tc_parse_size(value, MAX_SIDE, &o->width, &o->height))
                return bad_usage("bad size '%s' (WxH, each 1..16384)", value);
        } else if (strcmp(name, "--mode") == 0) {
            if (demo_mode_parse(value, &o->mode))
                return bad_usage("unknown mode '%s' (fast, float, double or mesa)", value);
        } else if (strcmp(name, "--tess") == 0) {
            if (!tc_parse_long(value, 1, 8192, &n))
                return bad_usage("bad tessellation '%s' (an integer 1..8192)", value);
            o->tess = (int)n;
        } else if (strcmp(name, "--frames") == 0) {
            if (!tc_parse_long(value, 1, MAX_FRAMES, &o->frames))
                return bad_usage("bad frame count '%s' (an integer 1..10000000)", value);
        } else if (strcmp(name, "--keys") == 0) {
            int rc = check_keys(value);
            if (rc >= 0)
                return rc;
            o->keys = value;
        } else if (strcmp(name, "--screenshot") == 0) {
            if (!*value)
                return bad_usage("empty screenshot file name%s", "");
            o->screenshot = value;
        } else if (strcmp(name, "--data") == 0) {
            if (!*value)
                return bad_usage("empty data directory%s", "");
            o->data = value;
        } else {
            return bad_usage("unknown option '%s'", arg);
        }
    }
    if (more)
        return more;
    long nkeys = o->keys ? (long)strlen(o->keys) : 0;
    if (o->frames && nkeys > o->frames)
        return bad_usage("--keys has more keys than --frames has frames%s", "");
    if (!o->frames && nkeys)
        o->frames = nkeys + 1;
    return -1;
}

/* ---- the scene and the pictures --------------------------------------- */

static int load_scene(app *a)
{
    if (a->scene_loaded)
        tc_scene_free(&a->scene);
    a->scene_loaded = false;
    tc_scene_options so = {.kind = a->st.scene, .tess = a->st.tess, .data_dir = a->opt.data};
    tc_err err;
    if (tc_scene_load(&a->scene, &so, &err)) {
        fprintf(stderr, "litgl-demo: %s\n", err.msg);
        if (!a->opt.data)
            fprintf(stderr, "litgl-demo: (data directory %s; set --data DIR or LITGL_DATA)\n",
                    tc_data_dir(NULL));
        return -1;
    }
    a->scene_loaded = true;
    return 0;
}

/* The back buffer of the frame just drawn, before it is swapped. */
static int save_screenshot(const char *path, int w, int h)
{
    tc_err err;
    tc_image img = {.width = w, .height = h, .channels = 4, .bottom_up = true,
                    .pixels = malloc((size_t)w * (size_t)h * 4)};
    if (!img.pixels) {
        fprintf(stderr, "litgl-demo: out of memory for a %dx%d screenshot\n", w, h);
        return -1;
    }
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels);
    GLenum e = glGetError();
    int rc = e == GL_NO_ERROR ? tc_image_write(path, &img, 3, &err) : -1;
    free(img.pixels);
    if (e != GL_NO_ERROR)
        fprintf(stderr, "litgl-demo: glReadPixels failed (GL error 0x%04x)\n", e);
    else if (rc)
        fprintf(stderr, "litgl-demo: %s\n", err.msg);
    else
        printf("litgl-demo: wrote %s (%dx%d)\n", path, w, h);
    return rc;
}

/* litgl-demo-001.png, -002, ...: the first name not yet taken. */
static int save_numbered_screenshot(app *a, int w, int h)
{
    char path[64];
    for (;;) {
        snprintf(path, sizeof path, "litgl-demo-%03d.png", ++a->shot_number);
        FILE *f = fopen(path, "rb");
        if (!f)
            break;
        fclose(f);
    }
    return save_screenshot(path, w, h);
}

static long long refined_vertices(void)
{
    long long n = 0;
    litglGetInteger64v(LITGL_REFINED_VERTICES, &n);
    return n;
}

static long long lit_vertices(void)
{
    long long n = 0;
    litglGetInteger64v(LITGL_LIT_VERTICES, &n);
    return n;
}

/* ---- the title and the summary ---------------------------------------- */

/* 1234567 -> "1.23M" */
static void count_text(char *buf, size_t len, double n)
{
    if (n >= 1e6)
        snprintf(buf, len, "%.2fM", n / 1e6);
    else if (n >= 1e4)
        snprintf(buf, len, "%.0fk", n / 1e3);
    else
        snprintf(buf, len, "%.0f", n);
}

static void update_title(app *a, double now)
{
    if (!a->recent_frames)
        return;
    double frames = (double)a->recent_frames;
    char state[320], submitted[16], lit[16], refined[16], title[640];
    demo_describe(&a->st, state, sizeof state);
    count_text(submitted, sizeof submitted, (double)a->recent_submitted / frames);
    count_text(lit, sizeof lit, (double)a->recent_lit / frames);
    count_text(refined, sizeof refined, (double)a->recent_refined / frames);
    snprintf(title, sizeof title,
             "litgl-demo: %s | draw %.2f ms, frame %.2f ms | %s vertices, %s lit by litgl, %s refined",
             state, 1e3 * a->recent_draw / frames, 1e3 * (now - a->recent_start) / frames,
             submitted, lit, refined);
    glfwSetWindowTitle(a->window, title);
    a->recent_frames = 0;
    a->recent_draw = 0.0;
    a->recent_lit = a->recent_submitted = a->recent_refined = 0;
    a->recent_start = now;
}

static void print_summary(const app *a, long frames, int w, int h)
{
    printf("litgl-demo: %ld frame%s at %dx%d; last view: ", frames, frames == 1 ? "" : "s",
           w, h);
    char state[256];
    demo_describe(&a->st, state, sizeof state);
    printf("%s\n", state);
    for (int m = 0; m < DEMO_MODE_COUNT; m++) {
        const mode_totals *t = &a->totals[m];
        if (!t->frames)
            continue;
        double n = (double)t->frames;
        printf("  %-13s %6ld frames, draw %.3f ms mean (min %.3f ms), %lld vertices "
               "submitted and %lld lit by litgl per frame\n",
               demo_mode_name((demo_mode)m), t->frames, 1e3 * t->draw_seconds / n,
               1e3 * t->draw_min, (long long)((double)t->submitted / n),
               (long long)((double)t->lit / n));
    }
    if (a->gl_errors)
        printf("  %ld GL error%s\n", a->gl_errors, a->gl_errors == 1 ? "" : "s");
}

/* ---- input ------------------------------------------------------------ */

static void on_char(GLFWwindow *w, unsigned int codepoint)
{
    app *a = glfwGetWindowUserPointer(w);
    demo_key(&a->st, codepoint);
}

/* Keys without a character: the same actions as their letters. */
static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)scancode;
    (void)mods;
    if (action == GLFW_RELEASE)
        return;
    app *a = glfwGetWindowUserPointer(w);
    switch (key) {
    case GLFW_KEY_ESCAPE: demo_key(&a->st, 'q'); break;
    case GLFW_KEY_LEFT: demo_key(&a->st, 'h'); break;
    case GLFW_KEY_RIGHT: demo_key(&a->st, 'l'); break;
    case GLFW_KEY_UP: demo_key(&a->st, ']'); break;
    case GLFW_KEY_DOWN: demo_key(&a->st, '['); break;
    default: break;
    }
}

static void on_glfw_error(int code, const char *description)
{
    fprintf(stderr, "litgl-demo: GLFW error 0x%x: %s\n", code, description);
}

/* ---- the loop --------------------------------------------------------- */

/* Carry out what the keys asked for before a frame.  -1 on a failure. */
static int before_frame(app *a, double dt)
{
    if (a->st.reload) {
        a->st.reload = false;
        if (load_scene(a))
            return -1;
    }
    if (a->st.mode != a->applied_mode) {
        GLenum e = demo_view_set_mode(a->st.mode);
        if (e != GL_NO_ERROR) {
            fprintf(stderr, "litgl-demo: litgl rejected mode %s (GL error 0x%04x)\n",
                    demo_mode_name(a->st.mode), e);
            return -1;
        }
        a->applied_mode = a->st.mode;
    }
    demo_tick(&a->st, dt);
    return 0;
}

/* Draw one frame, count it, and save it if asked.  -1 on a failure. */
static int draw_frame(app *a, long frame, bool last, int w, int h)
{
    long long lit0 = lit_vertices(), refined0 = refined_vertices();
    double t0 = glfwGetTime();
    long long submitted = demo_view_render(&a->view, &a->scene, &a->st, w, h);
    glFinish();
    double draw = glfwGetTime() - t0;
    long long lit = lit_vertices() - lit0, refined = refined_vertices() - refined0;
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        a->gl_errors++;
        fprintf(stderr, "litgl-demo: GL error 0x%04x in frame %ld\n", e, frame);
        while (glGetError() != GL_NO_ERROR) {
        }
    }

    mode_totals *t = &a->totals[a->st.mode];
    if (!t->frames || draw < t->draw_min)
        t->draw_min = draw;
    t->frames++;
    t->draw_seconds += draw;
    t->submitted += submitted;
    t->lit += lit;
    a->recent_frames++;
    a->recent_draw += draw;
    a->recent_submitted += submitted;
    a->recent_lit += lit;
    a->recent_refined += refined;

    int rc = 0;
    if (a->st.screenshot) {
        a->st.screenshot = false;
        rc |= save_numbered_screenshot(a, w, h);
    }
    if (last && a->opt.screenshot)
        rc |= save_screenshot(a->opt.screenshot, w, h);
    return rc;
}

static int run(app *a)
{
    const options *o = &a->opt;
    long nkeys = o->keys ? (long)strlen(o->keys) : 0;
    bool scripted = o->frames > 0;
    long frame = 0;
    int w = 0, h = 0, rc = 0;
    double last_time = glfwGetTime();
    a->recent_start = last_time;
    for (;;) {
        if (frame < nkeys)
            demo_key(&a->st, (unsigned char)o->keys[frame]);
        double now = glfwGetTime();
        if (before_frame(a, scripted ? SCRIPT_DT : now - last_time)) {
            rc = 1;
            break;
        }
        last_time = now;
        glfwGetFramebufferSize(a->window, &w, &h);
        if (w <= 0 || h <= 0) { /* minimized: nothing to draw */
            glfwWaitEvents();
            if (glfwWindowShouldClose(a->window))
                break;
            continue;
        }
        bool last = a->st.quit || (scripted && frame + 1 >= o->frames);
        if (draw_frame(a, frame, last, w, h))
            rc = 1;
        frame++;
        glfwSwapBuffers(a->window);
        glfwPollEvents();
        now = glfwGetTime();
        if (now - a->recent_start >= TITLE_PERIOD || last)
            update_title(a, now);
        if (last)
            break;
        if (glfwWindowShouldClose(a->window) || a->st.quit) {
            /* Closed between frames: draw the final view once more for
             * --screenshot, which the last frame's swap has discarded. */
            if (o->screenshot) {
                a->st.quit = true;
                continue;
            }
            break;
        }
    }
    print_summary(a, frame, w, h);
    if (a->gl_errors)
        rc = 1;
    return rc;
}

static int open_window(app *a)
{
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        fprintf(stderr, "litgl-demo: cannot start GLFW (no display? DISPLAY=%s)\n",
                getenv("DISPLAY") ? getenv("DISPLAY") : "(unset)");
        return -1;
    }
    /* A legacy context: 2.1 is the newest version GLX and EGL give without
     * a profile, and fixed-function lighting is what litgl is for. */
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_SAMPLES, 0);
    a->window = glfwCreateWindow(a->opt.width, a->opt.height, "litgl-demo", NULL, NULL);
    if (!a->window) {
        fprintf(stderr, "litgl-demo: cannot open a %dx%d window with an OpenGL 2.1 "
                "context\n", a->opt.width, a->opt.height);
        glfwTerminate();
        return -1;
    }
    glfwSetWindowUserPointer(a->window, a);
    glfwSetCharCallback(a->window, on_char);
    glfwSetKeyCallback(a->window, on_key);
    glfwMakeContextCurrent(a->window);
    glfwSwapInterval(0); /* draw as fast as it goes: the frame time is the point */
    return 0;
}

int main(int argc, char **argv)
{
    static app a;
    int status = parse_args(argc, argv, &a.opt);
    if (status >= 0)
        return status;
    demo_state_init(&a.st, a.opt.scene, a.opt.mode);
    if (a.opt.tess) {
        if (a.opt.scene == TC_SCENE_BUNNY)
            fprintf(stderr, "litgl-demo: note: --tess does not apply to the bunny\n");
        else
            a.st.tess = a.opt.tess;
    }
    if (load_scene(&a))
        return 1;
    if (open_window(&a)) {
        tc_scene_free(&a.scene);
        return 1;
    }
    printf("litgl-demo: %s, %s\n", (const char *)glGetString(GL_RENDERER),
           (const char *)glGetString(GL_VERSION));
    demo_view_init(&a.view);
    a.applied_mode = DEMO_MODE_COUNT; /* none yet: before_frame sets it */
    status = run(&a);
    demo_view_free(&a.view);
    glfwDestroyWindow(a.window);
    glfwTerminate();
    tc_scene_free(&a.scene);
    return status;
}
