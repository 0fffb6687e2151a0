/* Calls the graspc firmware library from C: prints C_g of each model at its own stiffness
 * (the 2-RRR gripper at k_q = 300, sigma = 0 is the paper's (43)), one row per line after a
 * "model NAME STACK_BYTES" line, where STACK_BYTES is the stack the call used, measured by
 * painting the stack below this frame with a pattern and finding the deepest word the call
 * overwrote. Then regulates the gripper's k_q towards the Fig. 3 compliance (45) (the
 * paper's Sec. VI-A, which ends on the bounds with (47)), without and with contact
 * constraints: a "regulate CONSTRAINTS STACK_BYTES STOP OUTER INNER RUN_ALLOCATIONS
 * ALLOCATIONS ARENA_BYTES ARENA_CAPACITY" line, then "regulate.target", "regulate.kq" and
 * "regulate.c" lines (row-major). */
#include <stdint.h>
#include <stdio.h>

#include "graspc_firmware.h"

/* How much stack below main's frame is painted: more than any model needs (a call that
 * overwrites all of it is reported as an error, not as a figure). */
#define PAINT_WORDS (256 * 1024)
#define PATTERN UINT64_C(0x5AA5C33CF00FE11E)

/* The lowest painted address (an integer: the region outlives paint()'s frame only as
 * memory below main's frame, which the later calls reuse). */
static uintptr_t painted_at;

__attribute__((noinline)) static void paint(void) {
    volatile uint64_t stack[PAINT_WORDS];
    for (size_t i = 0; i < PAINT_WORDS; i++) {
        stack[i] = PATTERN;
    }
    painted_at = (uintptr_t)stack;
}

/* Bytes of the painted region (counted from its top, next to main's frame) that no longer
 * hold the pattern: the call's high-water mark. The call and paint() start at the same
 * depth (both are called from run()). */
static size_t used(void) {
    const volatile uint64_t *stack = (const volatile uint64_t *)painted_at;
    size_t i = 0;
    while (i < PAINT_WORDS && stack[i] == PATTERN) {
        i++;
    }
    return (PAINT_WORDS - i) * sizeof(uint64_t);
}

/* The measurement's control: a call that writes exactly CONTROL_BYTES of locals. */
#define CONTROL_BYTES 32768
__attribute__((noinline)) static void control(void) {
    volatile uint64_t buf[CONTROL_BYTES / sizeof(uint64_t)];
    for (size_t i = 0; i < CONTROL_BYTES / sizeof(uint64_t); i++) {
        buf[i] = (uint64_t)i;
    }
    (void)buf[0];
}

typedef int32_t (*compliance_fn)(const double *kq, const double *sigma, double *c_out);

static int run(const char *name, compliance_fn f, const double *kq, const double *sigma,
               size_t nu) {
    double c[36];
    paint();
    int status = f(kq, sigma, c);
    size_t stack = used();
    if (status != GRASPC_OK) {
        fprintf(stderr, "%s: graspc failed with status %d\n", name, status);
        return 1;
    }
    if (stack >= PAINT_WORDS * sizeof(uint64_t)) {
        fprintf(stderr, "%s: the call used more than the painted %zu bytes of stack\n", name,
                (size_t)(PAINT_WORDS * sizeof(uint64_t)));
        return 1;
    }
    printf("model %s %zu\n", name, stack);
    for (size_t r = 0; r < nu; r++) {
        for (size_t k = 0; k < nu; k++) {
            printf(k + 1 < nu ? "%.17g " : "%.17g\n", c[nu * r + k]);
        }
    }
    return 0;
}

/* The paper's Sec. VI-A towards (45): the target is C_g at k_q = 350, sigma = sigma(44)
 * (the Fig. 3 configuration), computed by this library; the regulation starts from
 * k_q = 300, sigma = 0. */
static int regulate(void) {
    const double kq350[GRASPC_RRR2D_NQ] = {350, 350, 350, 350, 350, 350};
    const double sigma44[GRASPC_RRR2D_NS] = {-0.76, 0.21, 0.54};
    double target[GRASPC_RRR2D_NU * GRASPC_RRR2D_NU];
    if (graspc_rrr2d_compliance(kq350, sigma44, target) != GRASPC_OK) {
        fprintf(stderr, "rrr2d: the target compliance failed\n");
        return 1;
    }
    const double kq0[GRASPC_RRR2D_NQ] = {300, 300, 300, 300, 300, 300};
    const double sigma0[GRASPC_RRR2D_NS] = {0, 0, 0};
    for (int32_t constraints = 0; constraints < 2; constraints++) {
        GraspcRrr2dRegulation r;
        paint();
        int status = graspc_rrr2d_regulate(target, kq0, sigma0, constraints, &r);
        size_t stack = used();
        if (status != GRASPC_OK) {
            fprintf(stderr, "rrr2d: the regulation failed with status %d\n", status);
            return 1;
        }
        if (stack >= PAINT_WORDS * sizeof(uint64_t)) {
            fprintf(stderr, "rrr2d: the regulation used more than the painted stack\n");
            return 1;
        }
        printf("regulate %d %zu %d %zu %zu %zu %zu %zu %zu\n", (int)constraints, stack,
               (int)r.stop, r.outer_iterations, r.inner_iterations, r.run_allocations,
               r.allocations, r.arena_bytes, r.arena_capacity);
        printf("regulate.target");
        for (size_t k = 0; k < GRASPC_RRR2D_NU * GRASPC_RRR2D_NU; k++) {
            printf(" %.17g", target[k]);
        }
        printf("\nregulate.kq");
        for (size_t k = 0; k < GRASPC_RRR2D_NQ; k++) {
            printf(" %.17g", r.kq[k]);
        }
        printf("\nregulate.c");
        for (size_t k = 0; k < GRASPC_RRR2D_NU * GRASPC_RRR2D_NU; k++) {
            printf(" %.17g", r.c[k]);
        }
        printf("\n");
    }
    return 0;
}

/* "Is this a grasp?" for rrr2d under the loads w (N, N, N·mm), one per line: "grasp w0 w1
   w2 verdict" (the GRASPC_GRASP_* bits); scripts/firmware-test compares them with the
   host build's `graspc compliance --w`. */
static int is_grasp(void) {
    const double sigma[GRASPC_RRR2D_NS] = {0, 0, 0};
    const double loads[][GRASPC_RRR2D_NU] = {{0, 0, 0}, {0, 10, 0}, {0, -10, 0}};
    for (size_t i = 0; i < sizeof loads / sizeof loads[0]; i++) {
        int32_t verdict = -1;
        int status = graspc_rrr2d_is_grasp(NULL, sigma, loads[i], &verdict);
        if (status != GRASPC_OK) {
            fprintf(stderr, "rrr2d: is_grasp failed with status %d\n", status);
            return 1;
        }
        printf("grasp %.17g %.17g %.17g %d\n", loads[i][0], loads[i][1], loads[i][2],
               (int)verdict);
    }
    return 0;
}

int main(void) {
    paint();
    control();
    /* its figure: CONTROL_BYTES plus its frame's few words (scripts/firmware-test checks) */
    printf("control %zu %d\n", used(), CONTROL_BYTES);
    const double kq[GRASPC_RRR2D_NQ] = {300, 300, 300, 300, 300, 300};
    const double sigma[GRASPC_RRR2D_NS] = {0, 0, 0};
    int failed = run("rrr2d", graspc_rrr2d_compliance, kq, sigma, GRASPC_RRR2D_NU);
#if defined(GRASPC_PINCH3D)
    const double sigma_p[GRASPC_PINCH3D_NS] = {0};
    failed |= run("pinch3d", graspc_pinch3d_compliance, NULL, sigma_p, GRASPC_PINCH3D_NU);
#endif
#if defined(GRASPC_DLR_HIT_II)
    const double sigma_d[GRASPC_DLR_HIT_II_NS] = {0};
    failed |= run("dlr_hit_ii", graspc_dlr_hit_ii_compliance, NULL, sigma_d,
                  GRASPC_DLR_HIT_II_NU);
#endif
    failed |= regulate();
    failed |= is_grasp();
    return failed;
}
