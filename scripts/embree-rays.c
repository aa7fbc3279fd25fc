/* Embree's side of `prism bench-rays`, measured on the same machine in the same run: loads an
 * OBJ (v and f lines; polygons fanned into triangles), builds an Embree scene, and traces each
 * ray file (the benchmark format of ../shared/tools/README.md) with rtcIntersect1, closest hit,
 * one ray per call, one thread, best of REPS repetitions. Prints the lines bench-rays prints.
 *
 *   apt-get install -y libembree-dev
 *   cc -O2 -o /tmp/embree-rays scripts/embree-rays.c -lembree3
 *   /tmp/embree-rays MESH.obj REPS RAYS.bin...
 *
 * Not part of the build or the tests: scripts/perf-figures.sh runs it when it is there. */
#include <embree3/rtcore.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static void *grow(void *p, size_t *cap, size_t need, size_t size) {
    if (need <= *cap) return p;
    *cap = need * 2;
    p = realloc(p, *cap * size);
    if (!p) { fprintf(stderr, "out of memory\n"); exit(1); }
    return p;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s MESH.obj REPS RAYS.bin...\n", argv[0]);
        return 2;
    }
    FILE *f = fopen(argv[1], "r");
    if (!f) { perror(argv[1]); return 1; }
    float *v = NULL; size_t nv = 0, cv = 0;
    unsigned *tri = NULL; size_t nt = 0, ct = 0;
    char line[4096];
    while (fgets(line, sizeof line, f)) {
        if (line[0] == 'v' && line[1] == ' ') {
            v = grow(v, &cv, nv + 1, 3 * sizeof(float));
            sscanf(line + 2, "%f %f %f", &v[3 * nv], &v[3 * nv + 1], &v[3 * nv + 2]);
            nv++;
        } else if (line[0] == 'f' && line[1] == ' ') {
            long idx[64]; int n = 0;
            char *p = line + 2;
            while (n < 64) {
                char *end;
                long i = strtol(p, &end, 10);
                if (end == p) break;
                idx[n++] = i < 0 ? (long)nv + i : i - 1;
                p = end;
                while (*p && *p != ' ' && *p != '\t' && *p != '\n') p++; /* skip /vt/vn */
            }
            for (int k = 1; k + 1 < n; k++) {
                tri = grow(tri, &ct, nt + 1, 3 * sizeof(unsigned));
                tri[3 * nt] = idx[0]; tri[3 * nt + 1] = idx[k]; tri[3 * nt + 2] = idx[k + 1];
                nt++;
            }
        }
    }
    fclose(f);
    int reps = atoi(argv[2]);
    RTCDevice dev = rtcNewDevice("threads=1");
    double t0 = now();
    RTCScene scene = rtcNewScene(dev);
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), nv);
    memcpy(vb, v, nv * 3 * sizeof(float));
    unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                           3 * sizeof(unsigned), nt);
    memcpy(ib, tri, nt * 3 * sizeof(unsigned));
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    printf("embree build: %.1f ms (%zu triangles)\n", (now() - t0) * 1e3, nt);
    for (int a = 3; a < argc; a++) {
        FILE *r = fopen(argv[a], "rb");
        if (!r) { perror(argv[a]); return 1; }
        int64_t n;
        if (fread(&n, 8, 1, r) != 1) { fprintf(stderr, "%s: short\n", argv[a]); return 1; }
        float *rays = malloc(n * 6 * sizeof(float));
        if (!rays || fread(rays, 6 * sizeof(float), n, r) != (size_t)n) {
            fprintf(stderr, "%s: short\n", argv[a]);
            return 1;
        }
        fclose(r);
        double best = INFINITY; long hits = 0;
        struct RTCIntersectContext ctx;
        for (int k = 0; k < reps; k++) {
            double s = now();
            hits = 0;
            for (int64_t i = 0; i < n; i++) {
                const float *q = rays + 6 * i;
                struct RTCRayHit rh;
                rtcInitIntersectContext(&ctx);
                rh.ray.org_x = q[0]; rh.ray.org_y = q[1]; rh.ray.org_z = q[2];
                rh.ray.dir_x = q[3]; rh.ray.dir_y = q[4]; rh.ray.dir_z = q[5];
                rh.ray.tnear = 0.0f; rh.ray.tfar = INFINITY;
                rh.ray.mask = -1; rh.ray.flags = 0; rh.ray.time = 0.0f;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene, &ctx, &rh);
                hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            }
            double e = now() - s;
            if (e < best) best = e;
        }
        const char *name = strrchr(argv[a], '/');
        printf("embree %s: %lld rays, %.2f Mrays/s, hit %.1f%%\n", name ? name + 1 : argv[a],
               (long long)n, n / best / 1e6, 100.0 * hits / n);
        free(rays);
    }
    rtcReleaseScene(scene);
    rtcReleaseDevice(dev);
    return 0;
}
