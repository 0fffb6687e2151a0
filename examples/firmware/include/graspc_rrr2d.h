/* graspc firmware example: the 2-RRR gripper of the paper (models/rrr2d), generated code
 * plus graspc-runtime without std, as a static library. See examples/firmware/src/lib.rs. */
#ifndef GRASPC_RRR2D_H
#define GRASPC_RRR2D_H

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. */
#define GRASPC_OK 0
#define GRASPC_ERROR 2
#define GRASPC_NO_EQUILIBRIUM 3

/* Solves the equilibrium for joint stiffness kq[6] (N·mm/rad) and synergy references
 * sigma[3] (rad, relative to q0), w = 0, and writes the grasp compliance C_g row-major into
 * c_out[9] (mm/N, rad/N, rad/(N·mm)). Returns GRASPC_OK, or an error status (c_out then
 * untouched). No heap allocation. */
int graspc_rrr2d_compliance(const double *kq, const double *sigma, double *c_out);

#ifdef __cplusplus
}
#endif

#endif
