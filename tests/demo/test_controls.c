/* litgl-demo's keys without a window: every key does what --help says
 * it does, the toggles undo themselves, the steps retrace each other, and
 * a key that means nothing changes nothing. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "demo/demo.h"

static int failures;

#define CHECK(cond)                                                           \
    do {                                                                      \
        if (!(cond)) {                                                        \
            fprintf(stderr, "%s:%d: FAIL: %s\n", __FILE__, __LINE__, #cond);  \
            failures++;                                                       \
        }                                                                     \
    } while (0)

static void press(demo_state *st, const char *keys)
{
    for (const char *k = keys; *k; k++)
        CHECK(demo_key(st, (unsigned char)*k));
}

static bool same(const demo_state *a, const demo_state *b)
{
    /* Compare field by field: padding is not part of the state. */
    return a->scene == b->scene && a->tess == b->tess && a->mode == b->mode &&
           a->ambient == b->ambient && a->diffuse == b->diffuse &&
           a->specular == b->specular && a->emission == b->emission &&
           a->attenuation == b->attenuation && a->spot == b->spot &&
           a->two_side == b->two_side && a->local_viewer == b->local_viewer &&
           a->separate_specular == b->separate_specular && a->texture == b->texture &&
           a->cut == b->cut && a->shininess_step == b->shininess_step &&
           a->orbit == b->orbit && a->spinning == b->spinning && a->reload == b->reload &&
           a->screenshot == b->screenshot && a->quit == b->quit;
}

static void test_defaults(void)
{
    demo_state st;
    demo_state_init(&st, TC_SCENE_TEAPOTS, DEMO_FLOAT);
    CHECK(st.tess == 14 && !st.local_viewer && st.mode == DEMO_FLOAT);
    CHECK(st.ambient && st.diffuse && st.specular);
    CHECK(!st.emission && !st.attenuation && !st.spot && !st.two_side);
    CHECK(!st.separate_specular && !st.texture && !st.cut && !st.spinning);
    CHECK(st.shininess_step == 0 && st.orbit == 0.0);
    CHECK(demo_shininess_scale(&st) == 1.0); /* the scene's shininess, exactly */
    CHECK(!st.reload && !st.screenshot && !st.quit);
    demo_state_init(&st, TC_SCENE_SPHERE, DEMO_MESA);
    CHECK(st.tess == 32 && st.local_viewer && st.mode == DEMO_MESA);
    demo_state_init(&st, TC_SCENE_BUNNY, DEMO_FAST);
    CHECK(st.tess == 0 && !st.local_viewer);
}

/* Each toggle flips its own field and nothing else, and flips it back. */
/* Adaptive shading's tolerance: 2 to start, halved by 9 and doubled by 0
 * within [1/8, 32]. */
static void test_tolerance(void)
{
    demo_state st;
    demo_state_init(&st, TC_SCENE_SPHERE, DEMO_FLOAT);
    CHECK(st.tolerance == 2.0 && !st.adaptive && !st.wireframe);
    press(&st, "9");
    CHECK(st.tolerance == 1.0);
    press(&st, "99999");
    CHECK(st.tolerance == DEMO_TOLERANCE_MIN);
    press(&st, "0000000000");
    CHECK(st.tolerance == DEMO_TOLERANCE_MAX);
    char line[512];
    press(&st, "f");
    demo_describe(&st, line, sizeof line);
    CHECK(strstr(line, "adaptive tol 32") != NULL);
}

static void test_toggles(void)
{
    static const struct {
        char key;
        size_t offset;
    } toggles[] = {
        {'a', offsetof(demo_state, ambient)},
        {'d', offsetof(demo_state, diffuse)},
        {'s', offsetof(demo_state, specular)},
        {'e', offsetof(demo_state, emission)},
        {'k', offsetof(demo_state, attenuation)},
        {'c', offsetof(demo_state, spot)},
        {'b', offsetof(demo_state, two_side)},
        {'v', offsetof(demo_state, local_viewer)},
        {'x', offsetof(demo_state, separate_specular)},
        {'t', offsetof(demo_state, texture)},
        {'u', offsetof(demo_state, cut)},
        {'o', offsetof(demo_state, spinning)},
        {'f', offsetof(demo_state, adaptive)},
        {'w', offsetof(demo_state, wireframe)},
    };
    for (size_t i = 0; i < sizeof toggles / sizeof toggles[0]; i++) {
        demo_state st, before;
        demo_state_init(&st, TC_SCENE_SPHERE, DEMO_FLOAT);
        before = st;
        bool *field = (bool *)((char *)&st + toggles[i].offset);
        bool was = *field;
        CHECK(demo_key(&st, (unsigned char)toggles[i].key));
        CHECK(*field == !was);
        *field = was;
        CHECK(same(&st, &before)); /* nothing else moved */
        *field = !was;
        CHECK(demo_key(&st, (unsigned char)toggles[i].key));
        CHECK(same(&st, &before));
    }
}

static void test_modes(void)
{
    demo_state st;
    demo_state_init(&st, TC_SCENE_TEAPOTS, DEMO_FLOAT);
    press(&st, "1");
    CHECK(st.mode == DEMO_FAST);
    press(&st, "3");
    CHECK(st.mode == DEMO_DOUBLE);
    press(&st, "4");
    CHECK(st.mode == DEMO_MESA);
    press(&st, "2");
    CHECK(st.mode == DEMO_FLOAT);
    press(&st, "m");
    CHECK(st.mode == DEMO_MESA);
    for (int m = 0; m < DEMO_MODE_COUNT; m++) {
        demo_mode back;
        CHECK(demo_mode_parse(demo_mode_short((demo_mode)m), &back) == 0 && back == (demo_mode)m);
    }
    demo_mode unused;
    CHECK(demo_mode_parse("slow", &unused) == -1);
    CHECK(demo_mode_parse(NULL, &unused) == -1);
}

static void test_shininess(void)
{
    demo_state st;
    demo_state_init(&st, TC_SCENE_SPHERE, DEMO_FLOAT);
    press(&st, "++");
    CHECK(st.shininess_step == 2 && demo_shininess_scale(&st) == 2.0);
    press(&st, "=--_");
    CHECK(st.shininess_step == 0);
    for (int i = 0; i < 40; i++)
        press(&st, "+");
    CHECK(st.shininess_step == DEMO_SHININESS_STEP_MAX);
    for (int i = 0; i < 40; i++)
        press(&st, "-");
    CHECK(st.shininess_step == DEMO_SHININESS_STEP_MIN);
    CHECK(demo_shininess_scale(&st) == 1.0 / 16.0);
}

/* Up then down comes back to every rung, and the default is a rung. */
static void test_tess(void)
{
    static const tc_scene_kind kinds[] = {TC_SCENE_TEAPOTS, TC_SCENE_SPHERE};
    for (size_t k = 0; k < 2; k++) {
        tc_scene_kind kind = kinds[k];
        int t = tc_scene_default_tess(kind);
        CHECK(demo_tess_down(kind, demo_tess_up(kind, t)) == t);
        CHECK(demo_tess_up(kind, demo_tess_down(kind, t)) == t);
        int lo = t, steps = 0;
        while (demo_tess_down(kind, lo) != lo && steps++ < 100)
            lo = demo_tess_down(kind, lo);
        CHECK(lo >= 1);
        int hi = lo;
        steps = 0;
        while (demo_tess_up(kind, hi) != hi && steps++ < 100) {
            int up = demo_tess_up(kind, hi);
            CHECK(up > hi);
            CHECK(demo_tess_down(kind, up) == hi);
            hi = up;
        }
        CHECK(hi > t);
    }
    CHECK(demo_tess_up(TC_SCENE_TEAPOTS, 40) == 40);   /* the top */
    CHECK(demo_tess_down(TC_SCENE_SPHERE, 2) == 2);    /* the bottom */
    CHECK(demo_tess_up(TC_SCENE_TEAPOTS, 15) == 20);   /* --tess 15 steps on */
    CHECK(demo_tess_down(TC_SCENE_TEAPOTS, 15) == 14);
    CHECK(demo_tess_up(TC_SCENE_TEAPOTS, 100) == 100); /* beyond: stays */
    CHECK(demo_tess_up(TC_SCENE_BUNNY, 0) == 0);

    demo_state st;
    demo_state_init(&st, TC_SCENE_SPHERE, DEMO_FLOAT);
    press(&st, "]");
    CHECK(st.tess == 45 && st.reload);
    st.reload = false;
    press(&st, "[[");
    CHECK(st.tess == 23 && st.reload);
    demo_state_init(&st, TC_SCENE_BUNNY, DEMO_FLOAT);
    press(&st, "][");
    CHECK(st.tess == 0 && !st.reload); /* nothing to load again */
}

static void test_orbit(void)
{
    demo_state st;
    demo_state_init(&st, TC_SCENE_TEAPOTS, DEMO_FLOAT);
    press(&st, "l");
    CHECK(st.orbit == DEMO_ORBIT_STEP);
    press(&st, "h");
    CHECK(st.orbit == 0.0);
    press(&st, "h");
    CHECK(st.orbit == 360.0 - DEMO_ORBIT_STEP);
    press(&st, "l");
    CHECK(st.orbit == 0.0);
    for (int i = 0; i < 24; i++)
        press(&st, "l");
    CHECK(st.orbit == 0.0);
    demo_tick(&st, 1.0);
    CHECK(st.orbit == 0.0); /* not spinning */
    press(&st, "o");
    demo_tick(&st, 0.5);
    CHECK(st.orbit == DEMO_SPIN_RATE * 0.5);
}

static void test_scene_reset_requests(void)
{
    demo_state st;
    demo_state_init(&st, TC_SCENE_TEAPOTS, DEMO_DOUBLE);
    press(&st, "sk");
    press(&st, "n");
    CHECK(st.scene == TC_SCENE_BUNNY && st.reload && st.mode == DEMO_DOUBLE);
    CHECK(st.specular && !st.attenuation); /* a new scene opens in its default view */
    press(&st, "n");
    CHECK(st.scene == TC_SCENE_SPHERE && st.tess == 32 && st.local_viewer);
    press(&st, "n");
    CHECK(st.scene == TC_SCENE_TEAPOTS && st.tess == 14);

    demo_state_init(&st, TC_SCENE_SPHERE, DEMO_FAST);
    demo_state fresh = st;
    press(&st, "adsekcbvxtu++]lo");
    st.reload = false;
    press(&st, "r");
    CHECK(st.reload); /* the tessellation went back */
    st.reload = false;
    CHECK(same(&st, &fresh));
    press(&st, "r");
    CHECK(!st.reload);

    press(&st, "p");
    CHECK(st.screenshot && !st.quit);
    press(&st, "q");
    CHECK(st.quit);

    demo_state_init(&st, TC_SCENE_TEAPOTS, DEMO_FLOAT);
    fresh = st;
    press(&st, " .");
    CHECK(same(&st, &fresh));
}

static void test_unknown_keys(void)
{
    static const unsigned int unknown[] = {0, 'Z', 'A', '\n', '\t', 127, 200, 0x263A};
    demo_state st, before;
    demo_state_init(&st, TC_SCENE_TEAPOTS, DEMO_FLOAT);
    before = st;
    for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
        CHECK(!demo_key_known(unknown[i]));
        CHECK(!demo_key(&st, unknown[i]));
    }
    CHECK(same(&st, &before));
}

/* Whether a line of the key list has key as a word of its label column
 * ("  4 m       Mesa's own lighting": the first 12 characters). */
static bool help_lists(const char *help, char key)
{
    for (const char *line = help; *line;) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        for (size_t i = 2; i < len && i < 12; i++)
            if (line[i] == key && line[i - 1] == ' ' && (i + 1 == len || line[i + 1] == ' '))
                return true;
        if (!end)
            break;
        line = end + 1;
    }
    return false;
}

/* --help's key list names every key demo_key understands, and the summary
 * line says what is on. */
static void test_help_and_describe(void)
{
    static char help[8192];
    demo_keys_help(help, sizeof help);
    const char *all = demo_keys_all();
    CHECK(strlen(all) >= 30);
    for (const char *k = all; *k; k++) {
        CHECK(demo_key_known((unsigned char)*k));
        if (*k == ' ') {
            CHECK(strstr(help, "space") != NULL);
            continue;
        }
        bool found = help_lists(help, *k);
        if (!found)
            fprintf(stderr, "key '%c' is not in the help:\n%s", *k, help);
        CHECK(found);
    }
    CHECK(strstr(help, "specular") && strstr(help, "attenuation") && strstr(help, "spot"));
    CHECK(strstr(help, "Mesa") && strstr(help, "screenshot"));

    demo_state st;
    char line[512];
    demo_state_init(&st, TC_SCENE_SPHERE, DEMO_DOUBLE);
    press(&st, "s");
    demo_describe(&st, line, sizeof line);
    CHECK(strstr(line, "sphere tess 32") && strstr(line, "litgl double"));
    CHECK(strstr(line, "-spec") && strstr(line, "+diff") && strstr(line, "+local"));
    demo_state_init(&st, TC_SCENE_BUNNY, DEMO_MESA);
    demo_describe(&st, line, sizeof line);
    CHECK(strstr(line, "bunny |") && strstr(line, "Mesa"));
}

int main(void)
{
    test_defaults();
    test_toggles();
    test_tolerance();
    test_modes();
    test_shininess();
    test_tess();
    test_orbit();
    test_scene_reset_requests();
    test_unknown_keys();
    test_help_and_describe();
    if (failures) {
        fprintf(stderr, "test_controls: %d failure%s\n", failures, failures == 1 ? "" : "s");
        return 1;
    }
    printf("test_controls: ok\n");
    return 0;
}
