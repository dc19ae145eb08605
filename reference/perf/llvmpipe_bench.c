/* llvmpipe_bench: reference timings for render3d's rasterizer benchmark.
 *
 * Renders the benchmark scenes with Mesa llvmpipe (EGL surfaceless, desktop
 * GL 3.3 core) into a 1920x1080 RGBA8 + DEPTH24 FBO: depth test GL_LESS,
 * back-face culling (CCW front), per-pixel Blinn-Phong.  Timed frame =
 * glClear + glDrawElements + glFinish; 3 warm-up frames, median of N frames.
 *
 * Scenes (Z-up, right-handed; the C++ side must generate identical data):
 *   sphere_1k   uv_sphere(32, 16)      960 triangles
 *   sphere_100k uv_sphere(316, 158)    99,224 triangles
 *   sphere_1m   uv_sphere(1000, 500)   999,000 triangles
 *   grid_1m     plane y=0, 1000x500 quads, 1,000,000 triangles
 * Index order is given in make_sphere() / make_grid() below.
 *
 * Usage: llvmpipe_bench [--frames N] [--dump DIR] [scene...]
 * Prints "<scene> <median_ms> <median_cpu_ms>" per scene on stdout: wall time per frame, and
 * the process's CPU time per frame (all threads, llvmpipe's included).
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define W 1920
#define H 1080
#define WARMUP 3

typedef struct {
    float *vtx;      /* interleaved position.xyz, normal.xyz */
    uint32_t *idx;
    size_t nv, ni;
} Mesh;

static void die(const char *msg)
{
    fprintf(stderr, "llvmpipe_bench: %s\n", msg);
    exit(1);
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n);
    if (!p) die("out of memory");
    return p;
}

static void mesh_alloc(Mesh *m, size_t nv, size_t ni)
{
    m->vtx = xmalloc(nv * 6 * sizeof(float));
    m->idx = xmalloc(ni * sizeof(uint32_t));
    m->nv = nv;
    m->ni = 0;
}

static void put_vtx(Mesh *m, size_t i, float x, float y, float z,
                    float nx, float ny, float nz)
{
    float *v = m->vtx + 6 * i;
    v[0] = x; v[1] = y; v[2] = z; v[3] = nx; v[4] = ny; v[5] = nz;
}

static void put_tri(Mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    m->idx[m->ni++] = a; m->idx[m->ni++] = b; m->idx[m->ni++] = c;
}

/* Unit sphere; poles are repeated per slice, so (stacks+1)*slices vertices. */
static void make_sphere(Mesh *m, int slices, int stacks)
{
    const double pi = 3.14159265358979323846;
    mesh_alloc(m, (size_t)(stacks + 1) * slices,
               (size_t)6 * slices * (stacks - 1));
    for (int i = 0; i <= stacks; i++) {
        double th = pi * i / stacks;
        for (int j = 0; j < slices; j++) {
            double ph = 2.0 * pi * j / slices;
            float x = (float)(sin(th) * cos(ph)), y = (float)(sin(th) * sin(ph));
            float z = (float)cos(th);
            put_vtx(m, (size_t)i * slices + j, x, y, z, x, y, z);
        }
    }
    for (int i = 0; i < stacks; i++)
        for (int j = 0; j < slices; j++) {
            uint32_t a = i * slices + j, b = i * slices + (j + 1) % slices;
            uint32_t c = (i + 1) * slices + j, d = (i + 1) * slices + (j + 1) % slices;
            if (i != stacks - 1) put_tri(m, a, c, d);
            if (i != 0) put_tri(m, a, d, b);
        }
}

/* Screen-filling plane y=0 facing the camera at -y.  Vertex (i,k) has index
 * k*(nx+1)+i; each quad emits (v00,v10,v11), (v00,v11,v01), which is CCW as
 * seen from -y (screen right = +x, screen up = +z). */
static void make_grid(Mesh *m, int nx, int nz)
{
    const double h = 3.0 * tan(22.5 * 3.14159265358979323846 / 180.0);
    const double w = h * W / H;
    mesh_alloc(m, (size_t)(nx + 1) * (nz + 1), (size_t)6 * nx * nz);
    for (int k = 0; k <= nz; k++)
        for (int i = 0; i <= nx; i++)
            put_vtx(m, (size_t)k * (nx + 1) + i, (float)(-w + 2.0 * w * i / nx),
                    0.0f, (float)(-h + 2.0 * h * k / nz), 0.0f, -1.0f, 0.0f);
    for (int k = 0; k < nz; k++)
        for (int i = 0; i < nx; i++) {
            uint32_t v00 = k * (nx + 1) + i, v10 = v00 + 1;
            uint32_t v01 = v00 + nx + 1, v11 = v01 + 1;
            put_tri(m, v00, v10, v11);
            put_tri(m, v00, v11, v01);
        }
}

/* Column-major 4x4 helpers (GL convention). */
static void mat_mul(float *r, const float *a, const float *b)
{
    for (int c = 0; c < 4; c++)
        for (int rr = 0; rr < 4; rr++) {
            float s = 0;
            for (int k = 0; k < 4; k++) s += a[k * 4 + rr] * b[c * 4 + k];
            r[c * 4 + rr] = s;
        }
}

static void perspective(float *m, double fovy, double aspect, double n, double f)
{
    double t = 1.0 / tan(fovy / 2);
    memset(m, 0, 16 * sizeof(float));
    m[0] = (float)(t / aspect);
    m[5] = (float)t;
    m[10] = (float)((f + n) / (n - f));
    m[11] = -1.0f;
    m[14] = (float)(2 * f * n / (n - f));
}

static void normalize3(float *v)
{
    float l = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l; v[1] /= l; v[2] /= l;
}

static void cross3(float *r, const float *a, const float *b)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

static void look_at(float *m, const float *eye, const float *ctr, const float *up)
{
    float f[3] = {ctr[0] - eye[0], ctr[1] - eye[1], ctr[2] - eye[2]}, s[3], u[3];
    normalize3(f);
    cross3(s, f, up);
    normalize3(s);
    cross3(u, s, f);
    memset(m, 0, 16 * sizeof(float));
    for (int i = 0; i < 3; i++) {
        m[i * 4 + 0] = s[i];
        m[i * 4 + 1] = u[i];
        m[i * 4 + 2] = -f[i];
    }
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
    m[15] = 1.0f;
}

static const char *vs_src =
    "#version 330 core\n"
    "layout(location=0) in vec3 a_pos;\n"
    "layout(location=1) in vec3 a_nrm;\n"
    "uniform mat4 u_mvp;\n"
    "out vec3 v_pos;\n"
    "out vec3 v_nrm;\n"
    "void main() {\n"
    "  v_pos = a_pos;  /* model = identity, so object space = world space */\n"
    "  v_nrm = a_nrm;\n"
    "  gl_Position = u_mvp * vec4(a_pos, 1.0);\n"
    "}\n";

static const char *fs_src =
    "#version 330 core\n"
    "in vec3 v_pos;\n"
    "in vec3 v_nrm;\n"
    "uniform vec3 u_eye;\n"
    "uniform vec3 u_light;\n"
    "out vec4 o_col;\n"
    "void main() {\n"
    "  const vec3 C = vec3(0.8, 0.5, 0.2);\n"
    "  vec3 N = normalize(v_nrm);\n"
    "  vec3 V = normalize(u_eye - v_pos);\n"
    "  vec3 H = normalize(u_light + V);\n"
    "  float nl = dot(N, u_light);\n"
    "  vec3 I = 0.1 * C + 0.7 * C * max(nl, 0.0);\n"
    "  if (nl > 0.0) I += vec3(0.3 * pow(max(dot(N, H), 0.0), 32.0));\n"
    "  o_col = vec4(I, 1.0);\n"
    "}\n";

static GLuint compile(GLenum type, const char *src)
{
    GLuint s = glCreateShader(type);
    GLint ok;
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "%s\n", log);
        die("shader compile failed");
    }
    return s;
}

static GLuint make_program(void)
{
    GLuint p = glCreateProgram();
    GLint ok;
    glAttachShader(p, compile(GL_VERTEX_SHADER, vs_src));
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs_src));
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) die("program link failed");
    return p;
}

/* Surfaceless EGL: no window system, no X; forces llvmpipe. */
static void init_egl(void)
{
    setenv("LP_NUM_THREADS", "2", 0);       /* keep a caller's override */
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1); /* skip any GPU render node */

    const char *ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!ext || !strstr(ext, "EGL_MESA_platform_surfaceless"))
        die("EGL_MESA_platform_surfaceless not supported");
    EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA,
                                           EGL_DEFAULT_DISPLAY, NULL);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL))
        die("cannot initialise surfaceless EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) die("eglBindAPI(EGL_OPENGL_API) failed");

    static const EGLint cfg_attr[] = {
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, cfg_attr, &cfg, 1, &n) || n < 1)
        die("no suitable EGL config");
    static const EGLint ctx_attr[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, ctx_attr);
    if (ctx == EGL_NO_CONTEXT) die("cannot create GL 3.3 core context");
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        die("eglMakeCurrent (surfaceless) failed");

    const char *r = (const char *)glGetString(GL_RENDERER);
    fprintf(stderr, "GL_RENDERER: %s\nGL_VERSION: %s\nLP_NUM_THREADS=%s\n",
            r ? r : "?", (const char *)glGetString(GL_VERSION),
            getenv("LP_NUM_THREADS"));
    if (!r || !strstr(r, "llvmpipe")) die("renderer is not llvmpipe");
}

static void make_fbo(void)
{
    GLuint fbo, rb[2];
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        die("framebuffer incomplete");
    glViewport(0, 0, W, H);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static double median(double *t, int n)
{
    qsort(t, n, sizeof(double), cmp_double);
    return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

/* GL rows are bottom-up; PPM rows are top-down. */
static void dump_ppm(const char *dir, const char *name)
{
    unsigned char *px = xmalloc((size_t)W * H * 4), *row = xmalloc(W * 3);
    char path[4096];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    snprintf(path, sizeof path, "%s/%s.ppm", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f) die("cannot open dump file");
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--) {
        for (int x = 0; x < W; x++)
            memcpy(row + 3 * x, px + ((size_t)y * W + x) * 4, 3);
        fwrite(row, 1, W * 3, f);
    }
    fclose(f);
    free(px);
    free(row);
}

static double run_scene(const char *name, int frames, const char *dump_dir, double *cpu_median)
{
    Mesh m;
    if (!strcmp(name, "sphere_1k")) make_sphere(&m, 32, 16);
    else if (!strcmp(name, "sphere_100k")) make_sphere(&m, 316, 158);
    else if (!strcmp(name, "sphere_1m")) make_sphere(&m, 1000, 500);
    else if (!strcmp(name, "grid_1m")) make_grid(&m, 1000, 500);
    else die("unknown scene");

    GLuint vao, buf[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, m.nv * 6 * sizeof(float), m.vtx, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, m.ni * sizeof(uint32_t), m.idx, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, (void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, (void *)12);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    GLsizei count = (GLsizei)m.ni;
    free(m.vtx);
    free(m.idx);

    double *t = xmalloc(frames * sizeof(double)), *cpu = xmalloc(frames * sizeof(double));
    for (int f = 0; f < WARMUP + frames; f++) {
        double c0 = cpu_ms(), t0 = now_ms();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, 0);
        glFinish();
        if (f >= WARMUP) {
            t[f - WARMUP] = now_ms() - t0;
            cpu[f - WARMUP] = cpu_ms() - c0;
        }
    }
    if (glGetError() != GL_NO_ERROR) die("GL error while rendering");
    double med = median(t, frames);
    *cpu_median = median(cpu, frames);
    free(t);
    free(cpu);

    if (dump_dir) dump_ppm(dump_dir, name);
    glDeleteBuffers(2, buf);
    glDeleteVertexArrays(1, &vao);
    return med;
}

int main(int argc, char **argv)
{
    static const char *all[] = {"sphere_1k", "sphere_100k", "sphere_1m", "grid_1m"};
    const char *scenes[64], *dump_dir = NULL;
    int ns = 0, frames = 15;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--dump") && i + 1 < argc) dump_dir = argv[++i];
        else if (argv[i][0] == '-') {
            fprintf(stderr, "usage: %s [--frames N] [--dump DIR] [scene...]\n", argv[0]);
            return 2;
        } else if (ns < 64) scenes[ns++] = argv[i];
    }
    if (frames < 1) die("--frames must be >= 1");
    if (ns == 0)
        for (ns = 0; ns < 4; ns++) scenes[ns] = all[ns];
    for (int i = 0; i < ns; i++) { /* reject typos before the slow EGL setup */
        int ok = 0;
        for (int k = 0; k < 4; k++) ok |= !strcmp(scenes[i], all[k]);
        if (!ok) { fprintf(stderr, "unknown scene '%s'\n", scenes[i]); return 2; }
    }

    init_egl();
    make_fbo();

    GLuint prog = make_program();
    glUseProgram(prog);
    float eye[3] = {0, -3, 0}, ctr[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    float light[3] = {-1, -1, 1}, proj[16], view[16], mvp[16];
    normalize3(light);
    perspective(proj, 45.0 * 3.14159265358979323846 / 180.0, (double)W / H, 0.1, 100.0);
    look_at(view, eye, ctr, up);
    mat_mul(mvp, proj, view);
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_mvp"), 1, GL_FALSE, mvp);
    glUniform3fv(glGetUniformLocation(prog, "u_eye"), 1, eye);
    glUniform3fv(glGetUniformLocation(prog, "u_light"), 1, light);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);

    for (int i = 0; i < ns; i++) {
        double cpu;
        double ms = run_scene(scenes[i], frames, dump_dir, &cpu);
        printf("%s %.2f %.2f\n", scenes[i], ms, cpu);
        fflush(stdout);
    }
    return 0;
}
