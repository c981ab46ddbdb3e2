/* Instantiation benchmark of one FMU through its C ABI (built and run by
 * scripts/bench-instantiate).
 *
 * Loads the binary of an unpacked FMU (FMI 2.0: binaries/linux64, FMI 3.0:
 * binaries/x86_64-linux) with dlopen, then times ROUNDS times one Co-Simulation instantiation
 * with the FMU's own resources followed by its free (fmi2Instantiate + fmi2FreeInstance, or
 * fmi3InstantiateCoSimulation + fmi3FreeInstance) with CLOCK_MONOTONIC, and prints the median
 * and the 10th and 90th percentiles in microseconds. No instance lives between two rounds, so
 * each round pays whatever an instantiation in a fresh process would pay after the first.
 *
 * usage: bench-instantiate UNPACKED_FMU_DIR 2|3 [ROUNDS]
 * output: one line "<model> fmi<2|3> median <us> p10 <us> p90 <us>"
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void (*fmi2CallbackLogger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} fmi2CallbackFunctions;
typedef void (*fmi3LogMessageCallback)(void *, int, const char *, const char *);

static void logger2(void *env, const char *name, int s, const char *cat, const char *msg, ...) {
    (void)env;
    va_list ap;
    va_start(ap, msg);
    fprintf(stderr, "[%s %d %s] ", name, s, cat);
    vfprintf(stderr, msg, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void logger3(void *env, int s, const char *cat, const char *msg) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", s, cat, msg);
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The value of attribute `attr` of the XML into `out` (empty if absent). */
static void attribute(const char *xml, const char *attr, char *out, size_t n) {
    char key[64];
    snprintf(key, sizeof key, " %s=\"", attr);
    out[0] = 0;
    const char *p = strstr(xml, key);
    if (!p) return;
    p += strlen(key);
    size_t k = strcspn(p, "\"");
    if (k >= n) k = n - 1;
    memcpy(out, p, k);
    out[k] = 0;
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: %s UNPACKED_FMU_DIR 2|3 [ROUNDS]\n", argv[0]); return 2; }
    const char *dir = argv[1];
    int v3 = strcmp(argv[2], "3") == 0;
    long rounds = argc > 3 ? atol(argv[3]) : 2000;
    if (rounds < 1) rounds = 1;
    char path[4096], res[4200], id[256], guid[256];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); return 1; }
    fseek(f, 0, SEEK_END); long n = ftell(f); fseek(f, 0, SEEK_SET);
    char *xml = malloc(n + 1);
    if (fread(xml, 1, n, f) != (size_t)n) return 1;
    xml[n] = 0; fclose(f);
    attribute(xml, "modelIdentifier", id, sizeof id);
    attribute(xml, v3 ? "instantiationToken" : "guid", guid, sizeof guid);
    snprintf(path, sizeof path, "%s/binaries/%s/%s.so", dir, v3 ? "x86_64-linux" : "linux64", id);
    void *so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!so) { fprintf(stderr, "%s\n", dlerror()); return 1; }
    char *abs = realpath(dir, NULL);
    if (v3) snprintf(res, sizeof res, "%s/resources/", abs ? abs : dir);
    else snprintf(res, sizeof res, "file://%s/resources/", abs ? abs : dir);
    void *(*inst2)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int) =
        v3 ? NULL : dlsym(so, "fmi2Instantiate");
    void *(*inst3)(const char *, const char *, const char *, int, int, int, int, const unsigned *, size_t, void *,
                   fmi3LogMessageCallback, void *) = v3 ? dlsym(so, "fmi3InstantiateCoSimulation") : NULL;
    void (*free_instance)(void *) = dlsym(so, v3 ? "fmi3FreeInstance" : "fmi2FreeInstance");
    if ((v3 ? (void *)inst3 : (void *)inst2) == NULL || !free_instance) { fprintf(stderr, "missing symbols\n"); return 1; }
    fmi2CallbackFunctions cb = {logger2, calloc, free, NULL, NULL};
    double *dt = malloc(sizeof(double) * rounds);
    struct timespec a, b;
    for (long k = 0; k < rounds; k++) {
        clock_gettime(CLOCK_MONOTONIC, &a);
        void *c = v3 ? inst3("bench", guid, res, 0, 0, 0, 0, NULL, 0, NULL, logger3, NULL)
                     : inst2("bench", 1 /* fmi2CoSimulation */, guid, res, &cb, 0, 0);
        if (!c) { fprintf(stderr, "%s: instantiation failed\n", id); return 1; }
        free_instance(c);
        clock_gettime(CLOCK_MONOTONIC, &b);
        dt[k] = (b.tv_sec - a.tv_sec) * 1e6 + (b.tv_nsec - a.tv_nsec) * 1e-3;
    }
    qsort(dt, rounds, sizeof(double), cmp);
    printf("%s fmi%d median %.1f p10 %.1f p90 %.1f\n", id, v3 ? 3 : 2, dt[rounds / 2], dt[rounds / 10],
           dt[rounds * 9 / 10]);
    free(dt); free(xml); free(abs);
    return 0;
}
