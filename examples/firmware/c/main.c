/* Calls the graspc firmware library from C and prints C_g of the 2-RRR gripper at
 * k_q = 300, sigma = 0 (the paper's (43)), one row per line. */
#include <stdio.h>

#include "graspc_rrr2d.h"

int main(void) {
    const double kq[6] = {300, 300, 300, 300, 300, 300};
    const double sigma[3] = {0, 0, 0};
    double c[9];
    int status = graspc_rrr2d_compliance(kq, sigma, c);
    if (status != GRASPC_OK) {
        fprintf(stderr, "graspc_rrr2d_compliance failed: status %d\n", status);
        return 1;
    }
    for (int r = 0; r < 3; r++) {
        printf("%.17g %.17g %.17g\n", c[3 * r], c[3 * r + 1], c[3 * r + 2]);
    }
    return 0;
}
