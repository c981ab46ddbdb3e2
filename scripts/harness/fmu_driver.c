/* fmu_driver: a minimal FMI 2.0 Co-Simulation master in C, for what Python cannot do well:
 * running an FMU's shared library under valgrind, measuring resident memory over many
 * instantiate/free cycles, and hour-long runs.
 *
 *   fmu_driver run    SO GUID RESOURCE_URI STEPS H NR    memcheck sequence (see below);
 *                                                        NR = number of Real variables
 *   fmu_driver cycles SO GUID RESOURCE_URI N             N x instantiate/free, prints RSS
 *   fmu_driver long   SO GUID RESOURCE_URI STEPS H VR..  STEPS steps of H, prints the Real
 *                                                        values VR.. every 1/100 of the run
 *
 * `run`: instantiate, setup, initialize, STEPS steps, get + serialize the state, STEPS more
 * steps, deserialize + set the state, STEPS steps again (must reproduce the second stretch
 * bit for bit), terminate, free. Exit code 0 only if every call returned fmi2OK.
 * Errors and warnings the FMU logs go to stderr. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    (void)env;
    if (status == 0 && strcmp(category, "logEvents") != 0) return;
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s %d %s] ", name, status, category);
    vfprintf(stderr, message, ap);
    fputc('\n', stderr);
    va_end(ap);
}

#define FN(name, ret, ...) typedef ret (*name##_t)(__VA_ARGS__); static name##_t name
FN(fmi2Instantiate, fmi2Component, const char *, int, const char *, const char *,
   const fmi2CallbackFunctions *, int, int);
FN(fmi2FreeInstance, void, fmi2Component);
FN(fmi2SetupExperiment, fmi2Status, fmi2Component, int, double, double, int, double);
FN(fmi2EnterInitializationMode, fmi2Status, fmi2Component);
FN(fmi2ExitInitializationMode, fmi2Status, fmi2Component);
FN(fmi2Terminate, fmi2Status, fmi2Component);
FN(fmi2DoStep, fmi2Status, fmi2Component, double, double, int);
FN(fmi2GetReal, fmi2Status, fmi2Component, const fmi2ValueReference *, size_t, double *);
FN(fmi2GetFMUstate, fmi2Status, fmi2Component, fmi2FMUstate *);
FN(fmi2SetFMUstate, fmi2Status, fmi2Component, fmi2FMUstate);
FN(fmi2FreeFMUstate, fmi2Status, fmi2Component, fmi2FMUstate *);
FN(fmi2SerializedFMUstateSize, fmi2Status, fmi2Component, fmi2FMUstate, size_t *);
FN(fmi2SerializeFMUstate, fmi2Status, fmi2Component, fmi2FMUstate, char *, size_t);
FN(fmi2DeSerializeFMUstate, fmi2Status, fmi2Component, const char *, size_t, fmi2FMUstate *);

static void *lib;
static void *sym(const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "fmu_driver: %s not exported\n", name);
        exit(2);
    }
    return p;
}
#define LOAD(name) name = (name##_t)sym(#name)

static fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
static int failures = 0;
#define CHECK(call)                                                                   \
    do {                                                                              \
        fmi2Status s_ = (call);                                                       \
        if (s_ != 0) {                                                                \
            fprintf(stderr, "fmu_driver: %s returned %d\n", #call, s_);               \
            failures++;                                                               \
        }                                                                             \
    } while (0)

static long rss_kib(void) {
    long pages = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
    fclose(f);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/* Bytes the C allocator has handed out and not taken back (heap and mmapped chunks): unlike
 * the resident set it does not move when malloc trims or grows its arenas, so a leak of one
 * allocation per cycle shows exactly. */
static long heap_bytes(void) {
    struct mallinfo2 mi = mallinfo2();
    return (long)(mi.uordblks + mi.hblkhd);
}

static fmi2Component start(const char *guid, const char *uri, double t0) {
    fmi2Component c = fmi2Instantiate("driver", 1, guid, uri, &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmu_driver: fmi2Instantiate returned NULL\n");
        exit(1);
    }
    CHECK(fmi2SetupExperiment(c, 0, 0.0, t0, 0, 0.0));
    CHECK(fmi2EnterInitializationMode(c));
    CHECK(fmi2ExitInitializationMode(c));
    return c;
}

static double steps(fmi2Component c, double t, long n, double h) {
    for (long k = 0; k < n; k++) {
        CHECK(fmi2DoStep(c, t, h, 0));
        t += h;
    }
    return t;
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: fmu_driver run|cycles|long SO GUID RESOURCE_URI N [H [VR...]]\n");
        return 2;
    }
    const char *mode = argv[1], *so = argv[2], *guid = argv[3], *uri = argv[4];
    long n = atol(argv[5]);
    double h = argc > 6 ? atof(argv[6]) : 1e-3;
    lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "fmu_driver: %s\n", dlerror());
        return 2;
    }
    LOAD(fmi2Instantiate); LOAD(fmi2FreeInstance); LOAD(fmi2SetupExperiment);
    LOAD(fmi2EnterInitializationMode); LOAD(fmi2ExitInitializationMode); LOAD(fmi2Terminate);
    LOAD(fmi2DoStep); LOAD(fmi2GetReal); LOAD(fmi2GetFMUstate); LOAD(fmi2SetFMUstate);
    LOAD(fmi2FreeFMUstate); LOAD(fmi2SerializedFMUstateSize); LOAD(fmi2SerializeFMUstate);
    LOAD(fmi2DeSerializeFMUstate);

    if (strcmp(mode, "run") == 0) {
        size_t nv = argc > 7 ? (size_t)atol(argv[7]) : 0;
        fmi2ValueReference *vr = calloc(nv + 1, sizeof *vr);
        double *a = calloc(nv + 1, sizeof *a), *b = calloc(nv + 1, sizeof *b);
        for (size_t i = 0; i < nv; i++) vr[i] = (fmi2ValueReference)i;
        fmi2Component c = start(guid, uri, 0.0);
        double t = steps(c, 0.0, n, h);
        fmi2FMUstate st = NULL, st2 = NULL;
        CHECK(fmi2GetFMUstate(c, &st));
        size_t size = 0;
        CHECK(fmi2SerializedFMUstateSize(c, st, &size));
        char *blob = malloc(size ? size : 1);
        CHECK(fmi2SerializeFMUstate(c, st, blob, size));
        double t2 = steps(c, t, n, h);
        if (nv > 0) CHECK(fmi2GetReal(c, vr, nv, a));
        CHECK(fmi2DeSerializeFMUstate(c, blob, size, &st2));
        CHECK(fmi2SetFMUstate(c, st2));
        steps(c, t, n, h);
        if (nv > 0) CHECK(fmi2GetReal(c, vr, nv, b));
        if (memcmp(a, b, nv * sizeof(double)) != 0) {
            fprintf(stderr, "fmu_driver: restored run differs from the original\n");
            failures++;
        }
        CHECK(fmi2FreeFMUstate(c, &st));
        CHECK(fmi2FreeFMUstate(c, &st2));
        free(blob);
        free(vr);
        free(a);
        free(b);
        CHECK(fmi2Terminate(c));
        fmi2FreeInstance(c);
        printf("run: %ld + %ld steps of %g s to t = %g, state %zu bytes, %d failures\n", n, n, h,
               t2, size, failures);
    } else if (strcmp(mode, "cycles") == 0) {
        for (long k = 1; k <= n; k++) {
            fmi2Component c = fmi2Instantiate("driver", 1, guid, uri, &callbacks, 0, 0);
            if (!c) {
                fprintf(stderr, "fmu_driver: fmi2Instantiate returned NULL at cycle %ld\n", k);
                return 1;
            }
            fmi2FreeInstance(c);
            if (k % (n / 10 > 0 ? n / 10 : 1) == 0)
                printf("cycle %ld rss_kib %ld heap_bytes %ld\n", k, rss_kib(), heap_bytes());
        }
    } else if (strcmp(mode, "long") == 0) {
        int nv = argc - 7;
        fmi2ValueReference *vr = calloc(nv > 0 ? nv : 1, sizeof *vr);
        double *v = calloc(nv > 0 ? nv : 1, sizeof *v);
        for (int i = 0; i < nv; i++) vr[i] = (fmi2ValueReference)atol(argv[7 + i]);
        fmi2Component c = start(guid, uri, 0.0);
        double t = 0.0;
        long every = n / 100 > 0 ? n / 100 : 1;
        for (long k = 0; k < n; k++) {
            CHECK(fmi2DoStep(c, t, h, 1));
            t = (double)(k + 1) * h;
            if ((k + 1) % every == 0 || k == 0) {
                if (nv > 0) CHECK(fmi2GetReal(c, vr, (size_t)nv, v));
                printf("%.9g rss_kib %ld", t, rss_kib());
                for (int i = 0; i < nv; i++) printf(" %.17g", v[i]);
                printf("\n");
            }
            if (failures) break;
        }
        fmi2FreeInstance(c);
        free(vr);
        free(v);
    } else {
        fprintf(stderr, "fmu_driver: unknown mode %s\n", mode);
        return 2;
    }
    if (!getenv("NO_DLCLOSE")) dlclose(lib);
    return failures ? 1 : 0;
}
