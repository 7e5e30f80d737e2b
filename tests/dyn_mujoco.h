/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The two-link leg as a MuJoCo model, for the cross-check test and the
 * benchmark (never part of the library).
 *
 * MuJoCo frame: x forward, y lateral, z up. The thigh hangs from the hip
 * along −z; its hinge axis is −y so that a positive joint angle swings it
 * forward (+x), matching θt. The knee hinge is relative to the thigh with
 * axis +y, so its angle is the knee flexion θk = θt + θs. Hence
 *   qpos = [θt, θk], qvel = [θ̇t, θ̇k], qacc = [θ̈t, θ̈k]
 * and, by virtual work (Γ1 θ̇t + Γ2 θ̇s = (Γ1 − Γ2) θ̇t + Γ2 θ̇k),
 *   qfrc = [T1, τk] = [Γ1 − Γ2, Γ2].
 * A hip accelerating by (ax, ay) is the same as gravity (−ax, 0, −g − ay).
 * Armature, damping, contacts and limits are all off; inertias exact. */
#ifndef GAITDYN_TEST_DYN_MUJOCO_H
#define GAITDYN_TEST_DYN_MUJOCO_H

#include <mujoco/mujoco.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/model.h"

/* the MJCF of m, loaded through a MuJoCo virtual file (no file on disk);
 * NULL on failure with MuJoCo's message in err */
static inline mjModel* dyn_mujoco_load(const gdModel* m, char* err, int err_sz) {
  char xml[4096];
  const int n = snprintf(xml, sizeof xml,
          "<mujoco model=\"gaitdyn-two-link\">\n"
          "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
          "  <option gravity=\"0 0 %.17g\" timestep=\"0.001\" integrator=\"RK4\">\n"
          "    <flag contact=\"disable\" energy=\"enable\"/>\n"
          "  </option>\n"
          "  <worldbody>\n"
          "    <body name=\"thigh\" pos=\"0 0 0\">\n"
          "      <joint name=\"hip\" type=\"hinge\" axis=\"0 -1 0\" pos=\"0 0 0\" damping=\"0\" armature=\"0\" limited=\"false\"/>\n"
          "      <inertial pos=\"0 0 %.17g\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n"
          "      <body name=\"shank\" pos=\"0 0 %.17g\">\n"
          "        <joint name=\"knee\" type=\"hinge\" axis=\"0 1 0\" pos=\"0 0 0\" damping=\"0\" armature=\"0\" limited=\"false\"/>\n"
          "        <inertial pos=\"0 0 %.17g\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n"
          "      </body>\n"
          "    </body>\n"
          "  </worldbody>\n"
          "</mujoco>\n",
          -m->gravity, -m->thigh.com, m->thigh.mass, m->thigh.inertia, m->thigh.inertia,
          m->thigh.inertia, -m->thigh.length, -m->shank.com, m->shank.mass, m->shank.inertia,
          m->shank.inertia, m->shank.inertia);
  static mjVFS vfs; /* large: keep it off the stack */
  mj_defaultVFS(&vfs);
  if (n <= 0 || n >= (int)sizeof xml || mj_makeEmptyFileVFS(&vfs, "leg.xml", n) != 0) {
    snprintf(err, (size_t)err_sz, "cannot build the MJCF text");
    return NULL;
  }
  memcpy(vfs.filedata[mj_findFileVFS(&vfs, "leg.xml")], xml, (size_t)n);
  mjModel* mm = mj_loadXML("leg.xml", &vfs, err, err_sz);
  mj_deleteVFS(&vfs);
  return mm;
}

#endif
