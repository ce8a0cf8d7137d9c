/* compare.c: per-vertex colour differences in 8-bit levels, and the
 * vertices each comparison leaves out (ill-conditioned ones, and those on
 * which a named Mesa departure acts when Mesa is involved). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"

/* Below this distance to a discontinuity of the equation (|n.L| where a
 * specular term switches on, a cone's edge) float rounding may land on
 * either side: see cf_truth.margin. */
#define CF_MARGIN 1e-4

void cf_stats_add(cf_stats *s, double levels)
{
    s->max = fmax(s->max, levels);
    s->sum += levels;
    s->count++;
    if (levels <= 1.0)
        s->within1++;
}

void cf_stats_merge(cf_stats *into, const cf_stats *from)
{
    into->max = fmax(into->max, from->max);
    into->sum += from->sum;
    into->count += from->count;
    into->within1 += from->within1;
    into->excluded += from->excluded;
    into->departure += from->departure;
}

void cf_stats_json(FILE *f, const char *key, const cf_stats *s)
{
    fprintf(f, "\"%s\": {\"max\": %.4f, \"sum\": %.4f, \"count\": %zu, \"within1\": %zu, \"excluded\": %zu, "
               "\"departure\": %zu, \"dep_excluded\": [",
            key, s->max, s->sum, s->count, s->within1, s->excluded, s->departure);
    for (int b = 0; b < 8; b++)
        fprintf(f, "%s%zu", b ? ", " : "", s->dep_excluded[b]);
    fprintf(f, "], \"dep_differs\": [");
    for (int b = 0; b < 8; b++)
        fprintf(f, "%s%zu", b ? ", " : "", s->dep_differs[b]);
    fprintf(f, "]}");
}

static const float white[4] = {1, 1, 1, 1};

static const float *color_of(const cf_case *c, size_t i)
{
    return c->per_vertex_color ? c->mesh.col + 4 * i : white;
}

static double levels(const float a[4], const double b[4])
{
    double d = 0;
    for (int k = 0; k < 4; k++) {
        double x = fabs((double)a[k] - b[k]);
        if (isnan(x))
            x = 255; /* a NaN colour is as wrong as a colour can be */
        d = fmax(d, x);
    }
    return d * 255.0;
}

/* Departures that act on the whole case rather than on some vertices. */
static unsigned case_departures(const cf_case *c)
{
    /* Mesa keeps an earlier glMaterial value of the tracked parameter
     * until the next glColor: without per-vertex colours, every vertex. */
    return c->st.color_material && !c->per_vertex_color ? CF_DEP_CM_STALE : 0;
}

/* Whether vertex i, face f is left out of a comparison (and count why). */
static bool left_out(const cf_truth *t, int f, bool mask_departs, cf_stats *out)
{
    if (mask_departs && (t->departs[f] & cf_driver_departures())) {
        out->excluded++;
        out->departure++;
        return true;
    }
    if (t->margin[f] < CF_MARGIN) {
        out->excluded++;
        return true;
    }
    return false;
}

void cf_compare_colors(const cf_case *c, const cf_colors *a, const cf_colors *b, bool mask_departs, cf_stats *out)
{
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < c->mesh.n; i++) {
        cf_truth t;
        cf_truth_eval(&c->st, c->mesh.pos + 4 * i, c->mesh.nrm + 3 * i, color_of(c, i), &t);
        t.departs[0] |= case_departures(c);
        t.departs[1] |= case_departures(c);
        for (int f = 0; f < 2; f++) {
            if (a->seen[i][f] != b->seen[i][f]) {
                cf_stats_add(out, 255); /* one saw a vertex the other lost */
                continue;
            }
            if (!a->seen[i][f])
                continue;
            double bd[4];
            for (int k = 0; k < 4; k++)
                bd[k] = b->rgba[i][f][k];
            double d = levels(a->rgba[i][f], bd);
            int tf = c->st.two_side ? f : 0;
            if (left_out(&t, tf, mask_departs, out)) {
                unsigned bits = mask_departs ? t.departs[tf] & cf_driver_departures() : 0;
                for (int bit = 0; bit < 8; bit++)
                    if (bits & (1u << bit)) {
                        out->dep_excluded[bit]++;
                        out->dep_differs[bit] += d > 2.0;
                    }
                continue;
            }
            cf_stats_add(out, d);
        }
    }
}

void cf_compare_ref(const cf_case *c, const cf_colors *a, enum cf_ref ref, bool mask_departs, cf_stats *out)
{
    memset(out, 0, sizeof *out);
    lgl_env env;
    cf_state_env(&c->st, &env);
    for (size_t i = 0; i < c->mesh.n; i++) {
        const float *p = c->mesh.pos + 4 * i, *n = c->mesh.nrm + 3 * i, *col = color_of(c, i);
        cf_truth t;
        cf_truth_eval(&c->st, p, n, col, &t);
        t.departs[0] |= case_departures(c);
        t.departs[1] |= case_departures(c);
        double want[2][4];
        if (ref == CF_REF_TRUTH) {
            memcpy(want[0], t.front, sizeof want[0]);
            memcpy(want[1], c->st.two_side ? t.back : t.front, sizeof want[1]);
        } else {
            double dp[4] = {p[0], p[1], p[2], p[3]}, dn[3] = {n[0], n[1], n[2]};
            double dc[4] = {col[0], col[1], col[2], col[3]};
            lgl_ref_result r;
            lgl_reference_light(&env, dp, dn, dc, &r);
            memcpy(want[0], r.front, sizeof want[0]);
            memcpy(want[1], c->st.two_side ? r.back : r.front, sizeof want[1]);
        }
        for (int f = 0; f < 2; f++) {
            if (!a->seen[i][f] || left_out(&t, c->st.two_side ? f : 0, mask_departs, out))
                continue;
            cf_stats_add(out, levels(a->rgba[i][f], want[f]));
        }
    }
}

void cf_compare_pixels(const cf_case *c, int (*a)[3], int (*b)[3], bool mask_departs, cf_stats *out)
{
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < c->mesh.n; i++) {
        cf_truth t;
        cf_truth_eval(&c->st, c->mesh.pos + 4 * i, c->mesh.nrm + 3 * i, color_of(c, i), &t);
        t.departs[0] |= case_departures(c);
        if (a[i][0] < 0 || left_out(&t, 0, mask_departs, out))
            continue;
        double d = 0;
        for (int k = 0; k < 3; k++) {
            double want = b ? b[i][k] : fmin(1.0, t.front[k] + t.front_sec[k]) * 255.0;
            d = fmax(d, fabs(a[i][k] - want));
        }
        if (getenv("CF_DEBUG") && d > 2)
            fprintf(stderr, "pixel %zu: %d %d %d want prim %.3f %.3f %.3f sec %.3f %.3f %.3f\n", i, a[i][0], a[i][1],
                    a[i][2], t.front[0], t.front[1], t.front[2], t.front_sec[0], t.front_sec[1], t.front_sec[2]);
        cf_stats_add(out, d);
    }
}
