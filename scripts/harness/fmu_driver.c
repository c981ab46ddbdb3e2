/* fmu_driver: a minimal FMI 2.0 Co-Simulation master in C, for what Python cannot do well:
 * running an FMU's shared library under valgrind, measuring resident memory over many
 * instantiate/free cycles, and hour-long runs.
 *
 *   fmu_driver run    SO GUID RESOURCE_URI STEPS H NR    memcheck sequence (see below);
 *                                                        NR = number of Real variables
 *   fmu_driver cycles SO GUID RESOURCE_URI N             N x instantiate/free, prints RSS
 *   fmu_driver long   SO GUID RESOURCE_URI STEPS H VR..  STEPS steps of H, prints the Real
 *                                                        values VR.. every 1/100 of the run
 *   fmu_driver replay SO GUID RESOURCE_URI RUNS TRACE   RUNS replays of a master's calls,
 *                                                        each fmi2DoStep timed (see below)
 *
 * `run`: instantiate, setup, initialize, STEPS steps, get + serialize the state, STEPS more
 * steps, deserialize + set the state, STEPS steps again (must reproduce the second stretch
 * bit for bit), terminate, free. Exit code 0 only if every call returned fmi2OK.
 * Errors and warnings the FMU logs go to stderr.
 *
 * `replay`: the FMU's own doStep time of a co-simulation, without the master's (sweeplib.bench
 * writes TRACE from a Python run of one instance). TRACE is a text file of the calls that
 * master made on the instance, one a line:
 *   setup TOLDEF TOL T0 STOPDEF T1   fmi2SetupExperiment
 *   enter | exit                     fmi2EnterInitializationMode | fmi2ExitInitializationMode
 *   r|i|b N VR VALUE ... (N pairs)   fmi2SetReal | fmi2SetInteger | fmi2SetBoolean
 *   step T H                         fmi2DoStep(T, H, noSetFMUStatePriorToCurrentPoint = 1)
 *   get N VR ...                     fmi2GetReal, printed after the last run
 * It is read into memory first. Each run instantiates, makes the calls in order with
 * CLOCK_MONOTONIC read around every fmi2DoStep (nothing else is timed), then measures the
 * cost of that reading pattern around nothing (median of 5 x max(1000, steps) pairs), and
 * frees the instance. Prints "run K steps N dostep_ns NS clock_ns NS" per run, then
 * "values V ..." (%.17g) of the gets; every run must give them bit for bit. A status above
 * fmi2Warning fails the run. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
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
FN(fmi2SetReal, fmi2Status, fmi2Component, const fmi2ValueReference *, size_t, const double *);
FN(fmi2SetInteger, fmi2Status, fmi2Component, const fmi2ValueReference *, size_t, const int *);
FN(fmi2SetBoolean, fmi2Status, fmi2Component, const fmi2ValueReference *, size_t, const int *);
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

/* One call of a replay trace: kind ('S' setup, 'E' enter, 'X' exit, 'r', 'i', 'b' sets,
 * 's' step, 'g' get), its N values at AT in the value arrays, its numbers. */
typedef struct {
    char kind;
    size_t n, at;
    double a[5];
} op_t;

static op_t *ops;
static size_t n_ops;
static fmi2ValueReference *op_vr;
static double *op_real;
static int *op_int;
static size_t n_vals;

static void *grow(void *p, size_t n, size_t size) {
    p = realloc(p, n * size);
    if (!p) {
        fprintf(stderr, "fmu_driver: out of memory\n");
        exit(2);
    }
    return p;
}

static void read_trace(const char *path) {
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        exit(2);
    }
    size_t cap_ops = 0, cap_vals = 0;
    char word[16];
    while (fscanf(f, "%15s", word) == 1) {
        op_t op = {0};
        int ok = 1;
        if (strcmp(word, "setup") == 0) {
            op.kind = 'S';
            ok = fscanf(f, "%lf %lf %lf %lf %lf", &op.a[0], &op.a[1], &op.a[2], &op.a[3], &op.a[4]) == 5;
        } else if (strcmp(word, "enter") == 0) {
            op.kind = 'E';
        } else if (strcmp(word, "exit") == 0) {
            op.kind = 'X';
        } else if (strcmp(word, "step") == 0) {
            op.kind = 's';
            ok = fscanf(f, "%lf %lf", &op.a[0], &op.a[1]) == 2;
        } else if (strcmp(word, "r") == 0 || strcmp(word, "i") == 0 || strcmp(word, "b") == 0 ||
                   strcmp(word, "get") == 0) {
            op.kind = word[0];
            ok = fscanf(f, "%zu", &op.n) == 1;
            op.at = n_vals;
            if (n_vals + op.n > cap_vals) {
                cap_vals = 2 * (n_vals + op.n);
                op_vr = grow(op_vr, cap_vals, sizeof *op_vr);
                op_real = grow(op_real, cap_vals, sizeof *op_real);
                op_int = grow(op_int, cap_vals, sizeof *op_int);
            }
            for (size_t k = 0; ok && k < op.n; k++) {
                unsigned vr;
                double v = 0.0;
                ok = fscanf(f, "%u", &vr) == 1 && (op.kind == 'g' || fscanf(f, "%lf", &v) == 1);
                op_vr[n_vals + k] = vr;
                op_real[n_vals + k] = v;
                op_int[n_vals + k] = (int)v;
            }
            n_vals += op.n;
        } else {
            ok = 0;
        }
        if (!ok) {
            fprintf(stderr, "fmu_driver: %s: cannot read call %zu (%s)\n", path, n_ops + 1, word);
            exit(2);
        }
        if (n_ops == cap_ops) {
            cap_ops = 2 * cap_ops + 64;
            ops = grow(ops, cap_ops, sizeof *ops);
        }
        ops[n_ops++] = op;
    }
    fclose(f);
}

static long long now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static int cmp_ll(const void *a, const void *b) {
    long long x = *(const long long *)a, y = *(const long long *)b;
    return (x > y) - (x < y);
}

/* One replay; fills `got` with the gets' values. Returns the fmi2DoStep count, or -1. */
static long replay_once(const char *guid, const char *uri, double *got, long long *dostep_ns) {
    fmi2Component c = fmi2Instantiate("driver", 1, guid, uri, &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmu_driver: fmi2Instantiate returned NULL\n");
        return -1;
    }
    long steps = 0;
    size_t n_got = 0;
    long long acc = 0;
    fmi2Status s = 0;
    for (size_t k = 0; k < n_ops && s <= 1; k++) {
        const op_t *o = &ops[k];
        switch (o->kind) {
        case 'S': s = fmi2SetupExperiment(c, o->a[0] != 0, o->a[1], o->a[2], o->a[3] != 0, o->a[4]); break;
        case 'E': s = fmi2EnterInitializationMode(c); break;
        case 'X': s = fmi2ExitInitializationMode(c); break;
        case 'r': s = fmi2SetReal(c, op_vr + o->at, o->n, op_real + o->at); break;
        case 'i': s = fmi2SetInteger(c, op_vr + o->at, o->n, op_int + o->at); break;
        case 'b': s = fmi2SetBoolean(c, op_vr + o->at, o->n, op_int + o->at); break;
        case 'g': s = fmi2GetReal(c, op_vr + o->at, o->n, got + n_got); n_got += o->n; break;
        case 's': {
            long long a = now_ns();
            s = fmi2DoStep(c, o->a[0], o->a[1], 1);
            long long b = now_ns();
            acc += b - a;
            steps++;
            break;
        }
        }
        if (s > 1) fprintf(stderr, "fmu_driver: call %zu of the trace ('%c') returned %d\n", k + 1, o->kind, s);
    }
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    *dostep_ns = acc;
    return s > 1 ? -1 : steps;
}

static int replay(const char *guid, const char *uri, long runs, const char *trace) {
    read_trace(trace);
    size_t n_get = 0;
    for (size_t k = 0; k < n_ops; k++)
        if (ops[k].kind == 'g') n_get += ops[k].n;
    double *got = calloc(n_get + 1, sizeof *got), *first = calloc(n_get + 1, sizeof *first);
    for (long r = 1; r <= runs; r++) {
        long long dostep_ns = 0;
        long steps = replay_once(guid, uri, got, &dostep_ns);
        if (steps < 0) return 1;
        long pairs = steps > 1000 ? steps : 1000;
        long long probe[5];
        for (int j = 0; j < 5; j++) {
            long long tot = 0;
            for (long k = 0; k < pairs; k++) {
                long long a = now_ns();
                long long b = now_ns();
                tot += b - a;
            }
            probe[j] = tot;
        }
        qsort(probe, 5, sizeof probe[0], cmp_ll);
        printf("run %ld steps %ld dostep_ns %lld clock_ns %.3f\n", r, steps, dostep_ns, (double)probe[2] / pairs);
        if (r == 1) {
            memcpy(first, got, n_get * sizeof *got);
        } else if (memcmp(first, got, n_get * sizeof *got) != 0) {
            fprintf(stderr, "fmu_driver: replay %ld differs from replay 1\n", r);
            return 1;
        }
    }
    printf("values");
    for (size_t k = 0; k < n_get; k++) printf(" %.17g", got[k]);
    printf("\n");
    free(got);
    free(first);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: fmu_driver run|cycles|long|replay SO GUID RESOURCE_URI N [H [VR...] | TRACE]\n");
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
    LOAD(fmi2DeSerializeFMUstate); LOAD(fmi2SetReal); LOAD(fmi2SetInteger); LOAD(fmi2SetBoolean);

    if (strcmp(mode, "replay") == 0) {
        if (argc != 7) {
            fprintf(stderr, "usage: fmu_driver replay SO GUID RESOURCE_URI RUNS TRACE\n");
            return 2;
        }
        int rc = replay(guid, uri, n, argv[6]);
        if (!getenv("NO_DLCLOSE")) dlclose(lib);
        return rc;
    }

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
