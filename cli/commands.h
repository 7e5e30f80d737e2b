/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The gaitdyn subcommands: one X-macro line each, in the order --help lists
 * them. GD_CMD(name, summary): cli/cmd_<name>.c defines
 * int gd_cmd_<name>(int argc, char** argv), argv[0] being the command name. */
GD_CMD(analyze, "run everything the input supports (default: built-in synthetic trial)")
GD_CMD(report, "self-contained HTML report and figures from a results directory")
GD_CMD(inverse, "hip and knee torque of a trial from angles (CSV, .mot/.sto) or markers (.c3d, .trc)")
GD_CMD(model, "show the leg model of the [model] options (segments, derived constants); write it as JSON")
GD_CMD(simulate, "forward simulation of the leg (swing) with hip torque and knee damper")
GD_CMD(convert, "convert tables between CSV, OpenSim .mot/.sto and .trc (checked, atomic)")
GD_CMD(gyro, "gait events, temporal and spatial parameters from thigh/shank gyroscopes")
GD_CMD(info, "summary of a C3D file (points, rates, analog, events, force plates) or a table")
GD_CMD(capacity, "maximum voluntary joint torque (Anderson 2007) and percent of it over the gait cycle")
GD_CMD(actuator, "powered-knee/hip torque, power and energy demand per stride and speed; motor check")
GD_CMD(swing, "closed-loop swing simulation with a knee controller: toe clearance, heel-strike angles, torque, power")
GD_CMD(control, "run a knee controller over recorded sensor data at its own rate (commands CSV)")
GD_CMD(tune, "prosthetic knee valve opening(s) that follow the sound leg's recorded knee; damper identification")
