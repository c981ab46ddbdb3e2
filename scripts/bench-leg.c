/* doStep(1 ms) benchmark of Leg.fmu through its C ABI (built and run by scripts/bench-leg).
 *
 * Loads binaries/linux64/Leg.so of an unpacked FMU with dlopen, instantiates it with earth
 * gravity, 20 N.m on hip flexion and a 60 N band command (so the device, the passive joints
 * and the dynamics all work), then times every fmi2DoStep of 1 ms with CLOCK_MONOTONIC and
 * prints the median, the 10th and 90th percentiles and the mean.
 *
 * usage: bench-leg UNPACKED_FMU_DIR [STEPS]
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status;
typedef void (*fmi2CallbackLogger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status s, const char *cat, const char *msg, ...) {
    (void)env;
    va_list ap;
    va_start(ap, msg);
    fprintf(stderr, "[%s %d %s] ", name, s, cat);
    vfprintf(stderr, msg, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Value reference of variable `name` from modelDescription.xml (valueReference of the
 * ScalarVariable with that name), or -1. */
static long vr_of(const char *xml, const char *name) {
    char key[256];
    snprintf(key, sizeof key, "name=\"%s\"", name);
    const char *p = strstr(xml, key);
    if (!p) return -1;
    const char *v = strstr(p, "valueReference=\"");
    if (!v) return -1;
    return strtol(v + 16, NULL, 10);
}

#define LOAD(f) f = dlsym(so, #f); if (!f) { fprintf(stderr, "missing %s\n", #f); return 1; }

int main(int argc, char **argv) {
    if (argc < 2) { fprintf(stderr, "usage: %s UNPACKED_FMU_DIR [STEPS]\n", argv[0]); return 2; }
    const char *dir = argv[1];
    long steps = argc > 2 ? atol(argv[2]) : 20000;
    char path[4096], uri[4200], *xml;
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); return 1; }
    fseek(f, 0, SEEK_END); long n = ftell(f); fseek(f, 0, SEEK_SET);
    xml = malloc(n + 1); if (fread(xml, 1, n, f) != (size_t)n) return 1; xml[n] = 0; fclose(f);
    const char *g = strstr(xml, "guid=\""); char guid[128] = {0};
    if (g) { g += 6; size_t k = strcspn(g, "\""); if (k < sizeof guid) memcpy(guid, g, k); }
    snprintf(path, sizeof path, "%s/binaries/linux64/Leg.so", dir);
    void *so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!so) { fprintf(stderr, "%s\n", dlerror()); return 1; }
    fmi2Component (*fmi2Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    fmi2Status (*fmi2SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*fmi2EnterInitializationMode)(fmi2Component);
    fmi2Status (*fmi2ExitInitializationMode)(fmi2Component);
    fmi2Status (*fmi2SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*fmi2GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*fmi2DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*fmi2Terminate)(fmi2Component);
    void (*fmi2FreeInstance)(fmi2Component);
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)
    char *abs = realpath(dir, NULL);
    snprintf(uri, sizeof uri, "file://%s/resources/", abs ? abs : dir);
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = fmi2Instantiate("bench", 1 /* fmi2CoSimulation */, guid, uri, &cb, 0, 0);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 1; }
    const char *names[] = {"gravity[2]", "tau_human[3]", "band_force_command"};
    fmi2Real vals[] = {-9.81, 20.0, 60.0};
    fmi2ValueReference vrs[3];
    for (int i = 0; i < 3; i++) {
        long r = vr_of(xml, names[i]);
        if (r < 0) { fprintf(stderr, "no variable %s\n", names[i]); return 1; }
        vrs[i] = (fmi2ValueReference)r;
    }
    if (fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) || fmi2EnterInitializationMode(c) ||
        fmi2SetReal(c, vrs, 3, vals) || fmi2ExitInitializationMode(c)) {
        fprintf(stderr, "initialization failed\n"); return 1;
    }
    double *dt = malloc(sizeof(double) * steps), t = 0.0, h = 0.001, sum = 0.0;
    struct timespec a, b;
    for (long k = 0; k < steps; k++) {
        clock_gettime(CLOCK_MONOTONIC, &a);
        fmi2Status s = fmi2DoStep(c, t, h, 1);
        clock_gettime(CLOCK_MONOTONIC, &b);
        if (s != 0) { fprintf(stderr, "doStep failed at t = %g (status %d)\n", t, s); return 1; }
        dt[k] = (b.tv_sec - a.tv_sec) * 1e6 + (b.tv_nsec - a.tv_nsec) * 1e-3;
        sum += dt[k];
        t += h;
    }
    fmi2ValueReference q3 = (fmi2ValueReference)vr_of(xml, "q[3]");
    fmi2Real hip = 0.0;
    fmi2GetReal(c, &q3, 1, &hip);
    qsort(dt, steps, sizeof(double), cmp);
    printf("Leg.fmu fmi2DoStep(1 ms), %ld steps (%.1f s simulated, hip flexion at end %.2f deg):\n",
           steps, t, hip * 57.29577951308232);
    printf("median %.3f us, p10 %.3f us, p90 %.3f us, mean %.3f us, real-time factor %.0f\n",
           dt[steps / 2], dt[steps / 10], dt[steps * 9 / 10], sum / steps, 1000.0 / dt[steps / 2]);
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    free(dt); free(xml); free(abs);
    return 0;
}
