/* controls.c: litgl-demo's keys, as one table that both demo_key and the
 * --help text are read from, so the two cannot drift apart. */
#include "demo.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void demo_state_init(demo_state *st, tc_scene_kind scene, demo_mode mode)
{
    *st = (demo_state){
        .scene = scene,
        .tess = tc_scene_default_tess(scene),
        .mode = mode,
        .ambient = true,
        .diffuse = true,
        .specular = true,
        /* The sphere scene is drawn with a local viewer (scene.c). */
        .local_viewer = scene == TC_SCENE_SPHERE,
        .tolerance = 2.0,
    };
}

/* Tessellation ladders, about a factor of sqrt 2 a step and through each
 * scene's default, so up and down retrace each other: the teapots'
 * subdivisions per patch side (24 teapots x 32 patches, so 40 is already
 * 2.5 million triangles) and the sphere's stacks (512: a million). */
static const int teapot_ladder[] = {1, 2, 3, 4, 5, 7, 10, 14, 20, 28, 40};
static const int sphere_ladder[] = {2, 3, 4, 6, 8, 11, 16, 23, 32, 45, 64, 91, 128,
                                    181, 256, 362, 512};

static const int *ladder(tc_scene_kind scene, size_t *count)
{
    switch (scene) {
    case TC_SCENE_TEAPOTS:
        *count = sizeof teapot_ladder / sizeof teapot_ladder[0];
        return teapot_ladder;
    case TC_SCENE_SPHERE:
        *count = sizeof sphere_ladder / sizeof sphere_ladder[0];
        return sphere_ladder;
    default:
        *count = 0;
        return NULL;
    }
}

/* The next rung above tess (or the top); a tess between rungs (--tess)
 * steps onto the ladder. */
int demo_tess_up(tc_scene_kind scene, int tess)
{
    size_t n;
    const int *l = ladder(scene, &n);
    if (!n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (l[i] > tess)
            return l[i];
    return tess > l[n - 1] ? tess : l[n - 1];
}

int demo_tess_down(tc_scene_kind scene, int tess)
{
    size_t n;
    const int *l = ladder(scene, &n);
    if (!n)
        return 0;
    for (size_t i = n; i-- > 0;)
        if (l[i] < tess)
            return l[i];
    return tess < l[0] ? tess : l[0];
}

double demo_shininess_scale(const demo_state *st)
{
    return pow(2.0, st->shininess_step / 2.0);
}

/* ---- the actions ------------------------------------------------------ */

static void set_mode(demo_state *st, demo_mode m) { st->mode = m; }
static void mode_fast(demo_state *st) { set_mode(st, DEMO_FAST); }
static void mode_float(demo_state *st) { set_mode(st, DEMO_FLOAT); }
static void mode_double(demo_state *st) { set_mode(st, DEMO_DOUBLE); }
static void mode_mesa(demo_state *st) { set_mode(st, DEMO_MESA); }

static void toggle_ambient(demo_state *st) { st->ambient = !st->ambient; }
static void toggle_diffuse(demo_state *st) { st->diffuse = !st->diffuse; }
static void toggle_specular(demo_state *st) { st->specular = !st->specular; }
static void toggle_emission(demo_state *st) { st->emission = !st->emission; }
static void toggle_attenuation(demo_state *st) { st->attenuation = !st->attenuation; }
static void toggle_spot(demo_state *st) { st->spot = !st->spot; }
static void toggle_two_side(demo_state *st) { st->two_side = !st->two_side; }
static void toggle_local_viewer(demo_state *st) { st->local_viewer = !st->local_viewer; }
static void toggle_separate(demo_state *st) { st->separate_specular = !st->separate_specular; }
static void toggle_texture(demo_state *st) { st->texture = !st->texture; }
static void toggle_cut(demo_state *st) { st->cut = !st->cut; }

static void shininess_up(demo_state *st)
{
    if (st->shininess_step < DEMO_SHININESS_STEP_MAX)
        st->shininess_step++;
}

static void shininess_down(demo_state *st)
{
    if (st->shininess_step > DEMO_SHININESS_STEP_MIN)
        st->shininess_step--;
}

static void set_tess(demo_state *st, int tess)
{
    if (tess != st->tess) {
        st->tess = tess;
        st->reload = true;
    }
}

static void tess_up(demo_state *st) { set_tess(st, demo_tess_up(st->scene, st->tess)); }
static void tess_down(demo_state *st) { set_tess(st, demo_tess_down(st->scene, st->tess)); }

/* Keep the angle in [0, 360) so the title stays readable. */
static void orbit_by(demo_state *st, double degrees)
{
    st->orbit = fmod(st->orbit + degrees, 360.0);
    if (st->orbit < 0.0)
        st->orbit += 360.0;
}

static void orbit_left(demo_state *st) { orbit_by(st, -DEMO_ORBIT_STEP); }
static void orbit_right(demo_state *st) { orbit_by(st, DEMO_ORBIT_STEP); }
static void toggle_spin(demo_state *st) { st->spinning = !st->spinning; }

void demo_tick(demo_state *st, double seconds)
{
    if (st->spinning)
        orbit_by(st, DEMO_SPIN_RATE * seconds);
}

static void next_scene(demo_state *st)
{
    static const tc_scene_kind order[] = {TC_SCENE_TEAPOTS, TC_SCENE_BUNNY, TC_SCENE_SPHERE};
    size_t i = 0;
    while (i < 3 && order[i] != st->scene)
        i++;
    demo_state_init(st, order[(i + 1) % 3], st->mode);
    st->reload = true;
}

static void reset(demo_state *st)
{
    int tess = st->tess;
    demo_state_init(st, st->scene, st->mode);
    st->reload = st->tess != tess;
}

static void toggle_adaptive(demo_state *st) { st->adaptive = !st->adaptive; }
static void toggle_wireframe(demo_state *st) { st->wireframe = !st->wireframe; }
static void tolerance_finer(demo_state *st)
{
    st->tolerance = st->tolerance / 2 < DEMO_TOLERANCE_MIN ? DEMO_TOLERANCE_MIN : st->tolerance / 2;
}
static void tolerance_coarser(demo_state *st)
{
    st->tolerance = st->tolerance * 2 > DEMO_TOLERANCE_MAX ? DEMO_TOLERANCE_MAX : st->tolerance * 2;
}

static void screenshot(demo_state *st) { st->screenshot = true; }
static void quit(demo_state *st) { st->quit = true; }
static void nothing(demo_state *st) { (void)st; }

typedef struct key_entry {
    const char *keys; /* the characters that do it */
    const char *help;
    void (*act)(demo_state *st);
} key_entry;

static const key_entry key_table[] = {
    {"1", "litgl lighting, fast precision (approximate pow and rsqrt)", mode_fast},
    {"2", "litgl lighting, float precision (Mesa parity; the default)", mode_float},
    {"3", "litgl lighting, double precision (the reference evaluator)", mode_double},
    {"4m", "Mesa's own lighting (litgl bypassed)", mode_mesa},
    {"a", "ambient term on/off (every light's ambient and the scene ambient)", toggle_ambient},
    {"d", "diffuse term on/off (every light's diffuse colour)", toggle_diffuse},
    {"s", "specular term on/off (every light's specular colour)", toggle_specular},
    {"e", "emission on/off (a warm glow on every material)", toggle_emission},
    {"k", "attenuation on/off (lights made positional, k0 + k2 d^2)", toggle_attenuation},
    {"c", "spot on/off (lights made positional, a cone aimed at the scene)", toggle_spot},
    {"b", "two-sided lighting on/off (back faces get a bluish back material)", toggle_two_side},
    {"v", "local viewer on/off", toggle_local_viewer},
    {"x", "separate specular colour on/off (visible over the texture, t)", toggle_separate},
    {"t", "checker texture on/off (GL_MODULATE)", toggle_texture},
    {"u", "cut the front half away on/off (shows the back faces, for b)", toggle_cut},
    {"f", "adaptive shading on/off (litgl refines triangles, crack-free, to the tolerance)", toggle_adaptive},
    {"9", "adaptive tolerance finer (/ 2, at least 1/8 level)", tolerance_finer},
    {"0", "adaptive tolerance coarser (x 2, at most 32 levels)", tolerance_coarser},
    {"w", "refined wireframe on/off (the refined triangles' edges, in white)", toggle_wireframe},
    {"+=", "shininess up (x sqrt 2, at most 128)", shininess_up},
    {"-_", "shininess down (/ sqrt 2)", shininess_down},
    {"]", "tessellation up (teapots, sphere; also the Up arrow)", tess_up},
    {"[", "tessellation down (also the Down arrow)", tess_down},
    {"h", "orbit the light left (also the Left arrow)", orbit_left},
    {"l", "orbit the light right (also the Right arrow)", orbit_right},
    {"o", "keep the light orbiting on/off", toggle_spin},
    {"n", "next scene (teapots, bunny, sphere)", next_scene},
    {"r", "reset the view (everything but the lighting mode)", reset},
    {"p", "save a screenshot (litgl-demo-NNN.png)", screenshot},
    {"q", "quit (also Escape)", quit},
    {" .", "nothing (a frame without a key, for --keys)", nothing},
};

#define KEY_COUNT (sizeof key_table / sizeof key_table[0])

static const key_entry *find_key(unsigned int key)
{
    if (key == 0 || key > 127)
        return NULL;
    for (size_t i = 0; i < KEY_COUNT; i++)
        if (strchr(key_table[i].keys, (int)key))
            return &key_table[i];
    return NULL;
}

bool demo_key_known(unsigned int key) { return find_key(key) != NULL; }

bool demo_key(demo_state *st, unsigned int key)
{
    const key_entry *k = find_key(key);
    if (!k)
        return false;
    k->act(st);
    return true;
}

const char *demo_keys_all(void)
{
    static char all[128];
    if (!all[0]) {
        size_t n = 0;
        for (size_t i = 0; i < KEY_COUNT; i++)
            for (const char *c = key_table[i].keys; *c && n + 1 < sizeof all; c++)
                all[n++] = *c;
        all[n] = '\0';
    }
    return all;
}

/* "a" -> "a", "+=" -> "+ =", " ." -> "space ." */
static void key_label(const char *keys, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    for (const char *c = keys; *c; c++) {
        int w = snprintf(buf + n, len - n, "%s%s", n ? " " : "",
                         *c == ' ' ? "space" : (char[]){*c, '\0'});
        if (w < 0 || (size_t)w >= len - n)
            return;
        n += (size_t)w;
    }
}

void demo_keys_help(char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < KEY_COUNT; i++) {
        char label[32];
        key_label(key_table[i].keys, label, sizeof label);
        int w = snprintf(buf + n, len - n, "  %-9s %s\n", label, key_table[i].help);
        if (w < 0 || (size_t)w >= len - n)
            return;
        n += (size_t)w;
    }
}

/* ---- names and the summary line --------------------------------------- */

static const char *const mode_names[DEMO_MODE_COUNT] = {
    "litgl fast", "litgl float", "litgl double", "Mesa lighting"};
static const char *const mode_shorts[DEMO_MODE_COUNT] = {"fast", "float", "double", "mesa"};

const char *demo_mode_name(demo_mode mode)
{
    return (unsigned)mode < DEMO_MODE_COUNT ? mode_names[mode] : "?";
}

const char *demo_mode_short(demo_mode mode)
{
    return (unsigned)mode < DEMO_MODE_COUNT ? mode_shorts[mode] : "?";
}

int demo_mode_parse(const char *name, demo_mode *out)
{
    for (int m = 0; m < DEMO_MODE_COUNT; m++)
        if (name && strcmp(name, mode_shorts[m]) == 0) {
            *out = (demo_mode)m;
            return 0;
        }
    return -1;
}

/* "+amb" when on, "-amb" when off. */
static const char *flag(bool on) { return on ? "+" : "-"; }

void demo_describe(const demo_state *st, char *buf, size_t len)
{
    char tess[24] = "", shading[48];
    if (st->adaptive)
        snprintf(shading, sizeof shading, "adaptive tol %g%s", st->tolerance, st->wireframe ? " +wire" : "");
    else
        snprintf(shading, sizeof shading, "vertex shading");
    if (st->scene != TC_SCENE_BUNNY)
        snprintf(tess, sizeof tess, " tess %d", st->tess);
    snprintf(buf, len,
             "%s%s | %s | %samb %sdiff %sspec %semis %satt %sspot | %s2side %slocal "
             "%ssep %stex %scut | shin x%.2g | light %.0f deg%s | %s",
             tc_scene_kind_name(st->scene), tess, demo_mode_name(st->mode),
             flag(st->ambient), flag(st->diffuse), flag(st->specular), flag(st->emission),
             flag(st->attenuation), flag(st->spot), flag(st->two_side),
             flag(st->local_viewer), flag(st->separate_specular), flag(st->texture),
             flag(st->cut), demo_shininess_scale(st), st->orbit,
             st->spinning ? " (orbiting)" : "", shading);
}
