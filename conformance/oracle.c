/* litgl-oracle: the per-pixel ground truth (issue 5, item 3).  The scene of
 * tools/common drawn by OSMesa alone -- no litgl in this program -- with a
 * GLSL program on the compatibility context that evaluates lighting.md per
 * pixel: the eye-space normal interpolated and renormalized at every pixel
 * (Phong shading), the equation evaluated there.  Written from the
 * contract, independently of src/light; it reads the lighting state from
 * GL's built-in uniforms (gl_LightSource, gl_FrontMaterial, gl_LightModel),
 * so it lights exactly the state the scene issued.
 *
 *   litgl-oracle --kind teapots|bunny|sphere [--tess N] --out FILE.png [--size WxH]
 *                [--specular blinn|phong]
 *
 * --specular phong: Phong's specular model (lighting.md, "Specular
 * model"), litgl's extension, instead of GL's Blinn.
 * --orbit N: N frames with the first light orbiting the scene
 * (tools/common/orbit.h, the wobble measure of litgl-bench), written as
 * FILE-000.png ... beside FILE (its .png stripped); --frame K with it:
 * frame K only, as FILE itself.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/image.h"
#include "common/orbit.h"
#include "common/scene.h"

static const char *vertex_src =
    "#version 120\n"
    "varying vec4 v_eye;\n"
    "varying vec3 v_normal;\n"
    "void main()\n"
    "{\n"
    "    v_eye = gl_ModelViewMatrix * gl_Vertex;\n"
    "    v_normal = gl_NormalMatrix * gl_Normal; /* the inverse transpose */\n"
    "    gl_Position = ftransform();             /* invariant with fixed function */\n"
    "}\n";

/* One face of lighting.md, per pixel.  pow(0, 0) is undefined in GLSL, so
 * max(x,0)^0 is written out as 1 (the contract's answer). */
static const char *fragment_src =
    "#version 120\n"
    "uniform int u_on[8];\n"
    "uniform int u_local_viewer, u_two_side, u_separate, u_phong;\n"
    "varying vec4 v_eye;\n"
    "varying vec3 v_normal;\n"
    "float powz(float x, float e) { return e == 0.0 ? 1.0 : pow(max(x, 0.0), e); }\n"
    "vec4 shade(vec3 n, vec4 V, gl_MaterialParameters m)\n"
    "{\n"
    "    vec3 E = u_local_viewer != 0 ? normalize(-V.xyz) : vec3(0.0, 0.0, 1.0);\n"
    "    vec3 sum = m.emission.rgb + m.ambient.rgb * gl_LightModel.ambient.rgb, spec = vec3(0.0);\n"
    "    for (int i = 0; i < 8; i++) {\n"
    "        if (u_on[i] == 0) continue;\n"
    "        vec4 P = gl_LightSource[i].position;\n"
    "        vec3 L;\n"
    "        float att = 1.0;\n"
    "        if (P.w != 0.0) {\n"
    "            L = normalize(P.xyz * V.w - V.xyz * P.w);\n"
    "            float d = length(P.xyz / P.w - V.xyz / V.w);\n"
    "            att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * d\n"
    "                         + gl_LightSource[i].quadraticAttenuation * d * d);\n"
    "        } else {\n"
    "            L = normalize(P.xyz);\n"
    "        }\n"
    "        float spot = 1.0;\n"
    "        if (gl_LightSource[i].spotCutoff != 180.0) {\n"
    "            float c = dot(-L, normalize(gl_LightSource[i].spotDirection));\n"
    "            spot = c < cos(radians(gl_LightSource[i].spotCutoff)) ? 0.0\n"
    "                                                                   : powz(c, gl_LightSource[i].spotExponent);\n"
    "        }\n"
    "        float ndl = dot(n, L);\n"
    "        float f = ndl > 0.0 ? 1.0 : 0.0; /* diffuse squashes specular */\n"
    "        vec3 H = L + E;\n"
    "        float s = dot(H, H) > 0.0 ? f * powz(dot(n, normalize(H)), m.shininess) : 0.0;\n"
    "        if (u_phong != 0) /* Phong: L reflected about n, against E */\n"
    "            s = f * powz(dot(2.0 * ndl * n - L, E), m.shininess);\n"
    "        sum += att * spot * (m.ambient.rgb * gl_LightSource[i].ambient.rgb\n"
    "                             + max(ndl, 0.0) * m.diffuse.rgb * gl_LightSource[i].diffuse.rgb);\n"
    "        spec += att * spot * s * m.specular.rgb * gl_LightSource[i].specular.rgb;\n"
    "    }\n"
    "    vec3 c = u_separate != 0 ? clamp(sum, 0.0, 1.0) + clamp(spec, 0.0, 1.0) : sum + spec;\n"
    "    return vec4(clamp(c, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));\n"
    "}\n"
    "void main()\n"
    "{\n"
    "    vec3 n = normalize(v_normal); /* renormalized per pixel */\n"
    "    if (u_two_side != 0 && !gl_FrontFacing)\n"
    "        gl_FragColor = shade(-n, v_eye, gl_BackMaterial);\n"
    "    else\n"
    "        gl_FragColor = shade(n, v_eye, gl_FrontMaterial);\n"
    "}\n";

static PFNGLCREATESHADERPROC CreateShader;
static PFNGLSHADERSOURCEPROC ShaderSource;
static PFNGLCOMPILESHADERPROC CompileShader;
static PFNGLGETSHADERIVPROC GetShaderiv;
static PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog;
static PFNGLCREATEPROGRAMPROC CreateProgram;
static PFNGLATTACHSHADERPROC AttachShader;
static PFNGLLINKPROGRAMPROC LinkProgram;
static PFNGLGETPROGRAMIVPROC GetProgramiv;
static PFNGLUSEPROGRAMPROC UseProgram;
static PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation;
static PFNGLUNIFORM1IPROC Uniform1i;
static PFNGLUNIFORM1IVPROC Uniform1iv;

#define LOAD(var, name)                                                                                          \
    do {                                                                                                         \
        OSMESAproc p = OSMesaGetProcAddress(name);                                                               \
        if (!p) {                                                                                                \
            fprintf(stderr, "litgl-oracle: no %s\n", name);                                                      \
            return -1;                                                                                           \
        }                                                                                                        \
        memcpy(&var, &p, sizeof p);                                                                              \
    } while (0)

static int load_gl(void)
{
    LOAD(CreateShader, "glCreateShader");
    LOAD(ShaderSource, "glShaderSource");
    LOAD(CompileShader, "glCompileShader");
    LOAD(GetShaderiv, "glGetShaderiv");
    LOAD(GetShaderInfoLog, "glGetShaderInfoLog");
    LOAD(CreateProgram, "glCreateProgram");
    LOAD(AttachShader, "glAttachShader");
    LOAD(LinkProgram, "glLinkProgram");
    LOAD(GetProgramiv, "glGetProgramiv");
    LOAD(UseProgram, "glUseProgram");
    LOAD(GetUniformLocation, "glGetUniformLocation");
    LOAD(Uniform1i, "glUniform1i");
    LOAD(Uniform1iv, "glUniform1iv");
    return 0;
}

static GLuint shader(GLenum kind, const char *src)
{
    GLuint s = CreateShader(kind);
    ShaderSource(s, 1, &src, NULL);
    CompileShader(s);
    GLint ok = 0;
    GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        GetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "litgl-oracle: shader: %s\n", log);
        return 0;
    }
    return s;
}

int main(int argc, char **argv)
{
    tc_scene_options opt = {TC_SCENE_SPHERE, 0, false, NULL};
    const char *out = "oracle.png";
    int w = 0, h = 0, phong = 0, orbit = 0, only = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--kind") && i + 1 < argc) {
            if (tc_scene_parse_kind(argv[++i], &opt.kind))
                return 2;
        } else if (!strcmp(argv[i], "--tess") && i + 1 < argc) {
            opt.tess = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
            out = argv[++i];
        } else if (!strcmp(argv[i], "--specular") && i + 1 < argc) {
            phong = !strcmp(argv[++i], "phong");
            if (!phong && strcmp(argv[i], "blinn"))
                return 2;
        } else if (!strcmp(argv[i], "--orbit") && i + 1 < argc) {
            orbit = atoi(argv[++i]);
            if (orbit < 1 || orbit > 1000)
                return 2;
        } else if (!strcmp(argv[i], "--frame") && i + 1 < argc) {
            only = atoi(argv[++i]);
            if (only < 0)
                return 2;
        } else if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            if (sscanf(argv[++i], "%dx%d", &w, &h) != 2)
                return 2;
        } else {
            fprintf(stderr, "usage: litgl-oracle --kind K [--tess N] --out FILE [--size WxH] [--specular blinn|phong]\n");
            return 2;
        }
    }
    if (only >= orbit) {
        fprintf(stderr, "litgl-oracle: --frame K needs --orbit N, K < N\n");
        return 2;
    }
    if (w <= 0 || h <= 0) {
        w = opt.kind == TC_SCENE_TEAPOTS ? 500 : 480;
        h = opt.kind == TC_SCENE_TEAPOTS ? 600 : 480;
    }
    tc_scene sc;
    tc_err err;
    if (tc_scene_load(&sc, &opt, &err)) {
        fprintf(stderr, "litgl-oracle: %s\n", err.msg);
        return 1;
    }
    unsigned char *pixels = calloc((size_t)w * (size_t)h, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, w, h) || load_gl())
        return 1;
    GLuint vs = shader(GL_VERTEX_SHADER, vertex_src), fs = shader(GL_FRAGMENT_SHADER, fragment_src);
    if (!vs || !fs)
        return 1;
    GLuint prog = CreateProgram();
    AttachShader(prog, vs);
    AttachShader(prog, fs);
    LinkProgram(prog);
    GLint linked = 0;
    GetProgramiv(prog, GL_LINK_STATUS, &linked);
    if (!linked) {
        fprintf(stderr, "litgl-oracle: link failed\n");
        return 1;
    }
    /* Pass 1, fixed function: the scene sets its state; read back what the
     * built-in uniforms cannot say (which lights are on, the light model). */
    tc_scene_render(&sc, w, h);
    GLint on[8], local = 0, two = 0, control = 0;
    for (int i = 0; i < 8; i++)
        on[i] = glIsEnabled(GL_LIGHT0 + (GLenum)i);
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &local);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &two);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &control);
    if (glIsEnabled(GL_COLOR_MATERIAL)) {
        fprintf(stderr, "litgl-oracle: colour material is not modelled\n");
        return 1;
    }
    /* Pass 2, the same scene with the program bound. */
    UseProgram(prog);
    Uniform1iv(GetUniformLocation(prog, "u_on"), 8, on);
    Uniform1i(GetUniformLocation(prog, "u_local_viewer"), local != 0);
    Uniform1i(GetUniformLocation(prog, "u_two_side"), two != 0);
    Uniform1i(GetUniformLocation(prog, "u_separate"), control == GL_SEPARATE_SPECULAR_COLOR);
    Uniform1i(GetUniformLocation(prog, "u_phong"), phong);
    int rc = 0;
    for (int k = 0; k < (orbit ? orbit : 1) && !rc; k++) {
        char path[4096];
        if (only >= 0 && k != only)
            continue;
        if (only >= 0) {
            snprintf(path, sizeof path, "%s", out);
            tc_orbit_render(&sc, w, h, k, orbit);
        } else if (orbit) {
            size_t stem = strlen(out) > 4 && !strcmp(out + strlen(out) - 4, ".png") ? strlen(out) - 4 : strlen(out);
            snprintf(path, sizeof path, "%.*s-%03d.png", (int)stem, out, k);
            tc_orbit_render(&sc, w, h, k, orbit);
        } else {
            snprintf(path, sizeof path, "%s", out);
            tc_scene_render(&sc, w, h);
        }
        glFinish();
        tc_image img = {w, h, 4, true, pixels};
        rc = tc_image_write(path, &img, 0, &err);
        if (rc)
            fprintf(stderr, "litgl-oracle: %s\n", err.msg);
    }
    printf("{\"kind\": \"oracle\", \"scene\": \"%s\", \"tess\": %d, \"out\": \"%s\", \"renderer\": \"%s\"}\n",
           tc_scene_kind_name(opt.kind), sc.tess, out, (const char *)glGetString(GL_RENDERER));
    OSMesaDestroyContext(ctx);
    free(pixels);
    tc_scene_free(&sc);
    return rc ? 1 : 0;
}
