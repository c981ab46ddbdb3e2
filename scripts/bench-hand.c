/* C-ABI benchmark of Hand.fmu: wall time of fmi2DoStep(h = 1 ms) with all five tendons
 * working (commands swept 0..150 N, so every finger moves and every bearing force is mapped).
 * Built and run by scripts/bench-hand, which passes the binary, the resource URI, the GUID and
 * the value references of tendon_force_command[1..5].
 * Usage: bench-hand <Hand.so> <resourceURI> <guid> <steps> <vr1> .. <vr5>
 */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define PI 3.14159265358979323846

typedef void *comp_t;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*release)(void *);
    void (*step_finished)(void *, int);
    void *env;
} callbacks_t;

static void logger(void *env, const char *name, int status, const char *cat, const char *msg, ...) {
    (void)env;
    fprintf(stderr, "[%s %d %s] %s\n", name, status, cat, msg);
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv) {
    if (argc != 10) {
        fprintf(stderr, "usage: %s <Hand.so> <resourceURI> <guid> <steps> <vr1..vr5>\n", argv[0]);
        return 2;
    }
    void *so = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!so) { fprintf(stderr, "%s\n", dlerror()); return 1; }
    comp_t (*inst)(const char *, int, const char *, const char *, const callbacks_t *, int, int) =
        (comp_t (*)(const char *, int, const char *, const char *, const callbacks_t *, int, int))dlsym(so, "fmi2Instantiate");
    int (*setup)(comp_t, int, double, double, int, double) = (int (*)(comp_t, int, double, double, int, double))dlsym(so, "fmi2SetupExperiment");
    int (*enter)(comp_t) = (int (*)(comp_t))dlsym(so, "fmi2EnterInitializationMode");
    int (*exit_)(comp_t) = (int (*)(comp_t))dlsym(so, "fmi2ExitInitializationMode");
    int (*set_real)(comp_t, const unsigned *, size_t, const double *) = (int (*)(comp_t, const unsigned *, size_t, const double *))dlsym(so, "fmi2SetReal");
    int (*do_step)(comp_t, double, double, int) = (int (*)(comp_t, double, double, int))dlsym(so, "fmi2DoStep");
    void (*free_)(comp_t) = (void (*)(comp_t))dlsym(so, "fmi2FreeInstance");
    if (!inst || !setup || !enter || !exit_ || !set_real || !do_step || !free_) { fprintf(stderr, "missing symbol\n"); return 1; }
    callbacks_t cb = {logger, calloc, free, NULL, NULL};
    comp_t c = inst("bench", 1, argv[3], argv[2], &cb, 0, 0);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 1; }
    long steps = atol(argv[4]);
    unsigned vr[5];
    for (int f = 0; f < 5; f++) vr[f] = (unsigned)atol(argv[5 + f]);
    if (setup(c, 0, 0.0, 0.0, 0, 0.0) || enter(c) || exit_(c)) { fprintf(stderr, "init failed\n"); return 1; }
    const double h = 1e-3;
    const long warm = 2000;
    double *dt = malloc(sizeof(double) * (size_t)steps);
    double t = 0.0, total = 0.0;
    for (long i = 0; i < warm + steps; i++) {
        double u[5];
        for (int f = 0; f < 5; f++) u[f] = 75.0 * (1.0 - cos(2.0 * PI * (t / 4.0 + 0.1 * f)));
        if (set_real(c, vr, 5, u)) { fprintf(stderr, "setReal failed\n"); return 1; }
        double a = now();
        int s = do_step(c, t, h, 1);
        double b = now();
        if (s) { fprintf(stderr, "doStep failed at t = %g\n", t); return 1; }
        if (i >= warm) { dt[i - warm] = b - a; total += b - a; }
        t += h;
    }
    qsort(dt, (size_t)steps, sizeof(double), cmp);
    printf("doStep(1 ms), Hand.fmu, 5 tendons active, %ld steps after %ld warm-up:\n", steps, warm);
    printf("  median %.2f us, p10 %.2f us, p90 %.2f us, p99 %.2f us, mean %.2f us\n",
           1e6 * dt[steps / 2], 1e6 * dt[steps / 10], 1e6 * dt[steps * 9 / 10],
           1e6 * dt[steps * 99 / 100], 1e6 * total / steps);
    free(dt);
    free_(c);
    dlclose(so);
    return 0;
}
