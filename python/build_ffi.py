# SPDX-License-Identifier: GPL-3.0-or-later
"""Generate the C source of gaitdyn's cffi extension (API mode).

Run by CMake: ``python3 build_ffi.py OUT.c``. The declarations below are the
subset of the public headers (include/gaitdyn/**) the Python package uses;
structures are declared with ``...;`` so the C compiler, which compiles the
generated file against the real headers, supplies their layout and checks
every declared member and signature."""
import sys

import cffi

CDEF = r"""
typedef enum gdStatus { GD_OK = 0, GD_ERR_ARG, GD_ERR_MODEL, GD_ERR_NONFINITE, GD_ERR_SINGULAR,
  GD_ERR_WORKSPACE, GD_ERR_NOMEM, GD_ERR_IO, GD_ERR_FORMAT, GD_ERR_UNITS, GD_ERR_DOMAIN,
  GD_ERR_NODATA, GD_ERR_UNSUPPORTED, GD_NSTATUS } gdStatus;
const char* gd_status_str(gdStatus s);
void gd_free(void* p);
#define GD_NWARNING ...
typedef struct gdWarningStat { long count; long last_index; } gdWarningStat;

/* core/model.h, preset.h, anthro.h */
typedef enum gdDamperLaw { GD_DAMPER_NONE = 0, GD_DAMPER_VISCOUS, GD_DAMPER_ORIFICE, ... } gdDamperLaw;
typedef struct gdSegment { double mass; double length; double com; double inertia; } gdSegment;
typedef struct gdDamper { gdDamperLaw law; double s; double b; double beta; double viscous;
  double piston_area; double orifice_area; double discharge; double density; double friction;
  double min_opening; } gdDamper;
typedef struct gdModel { char name[]; char source[]; double gravity; gdSegment thigh;
  gdSegment shank; gdDamper damper; double knee_min; double knee_max; double d11; double d22;
  double h; double g1; double g2; ...; } gdModel;
gdStatus gd_model_finalize(gdModel* m, char* err, size_t err_sz);
gdStatus gd_model_preset(gdModel* m, const char* name, char* err, size_t err_sz);
const char* const* gd_model_preset_names(void);
typedef enum gdAnthroTable { GD_ANTHRO_WINTER2009 = 0, GD_ANTHRO_DELEVA1996, ... } gdAnthroTable;
typedef enum gdSex { GD_SEX_MALE = 0, GD_SEX_FEMALE } gdSex;
typedef struct gdAnthroInput { double body_mass; double height; gdSex sex; gdAnthroTable table;
  double thigh_length; double shank_length; ...; } gdAnthroInput;
extern const gdAnthroInput gd_anthro_default_input;
gdStatus gd_anthro_model(gdModel* m, const gdAnthroInput* in, char* err, size_t err_sz);
gdStatus gd_model_load_json(gdModel* m, const char* path, char* err, size_t err_sz);
gdStatus gd_model_parse_json(gdModel* m, const char* text, size_t len, const char* what,
                             char* err, size_t err_sz);
gdStatus gd_model_to_json(const gdModel* m, char** res, char* err, size_t err_sz);

/* trial/trial.h */
typedef struct gdTrialSettings { double cutoff_hz; int order; double uniform_tol; ...; } gdTrialSettings;
extern const gdTrialSettings gd_trial_default_settings;
typedef struct gdTrial { size_t n; double rate_hz; double* time; double* qt; double* qs;
  double* knee; double* qdt; double* qds; double* qddt; double* qdds; double* tau_hip;
  double* tau_knee; double* tau_damper; double* hip_acc_x; double* hip_acc_y;
  gdWarningStat warning[]; ...; } gdTrial;
typedef struct gdTrialInputs { const double* hip_acc_x; const double* hip_acc_y;
  const double* valve; } gdTrialInputs;
gdStatus gd_trial_inverse(gdTrial* res, const gdModel* m, const gdTrialSettings* s, size_t n,
  const double* time, const double* qt, const double* qs, const gdTrialInputs* in, char* err,
  size_t err_sz);
gdStatus gd_trial_inverse_joints(gdTrial* res, const gdModel* m, const gdTrialSettings* s,
  size_t n, const double* time, const double* hip_flexion, const double* knee_flexion,
  const double* pelvis_tilt, const gdTrialInputs* in, char* err, size_t err_sz);
void gd_trial_free(gdTrial* t);

/* core/dynamics.h, trial/simulate.h */
typedef struct gdData { double time; double q[2]; double qd[2]; double qdd[2]; double hip_acc[2];
  double tau_hip; double tau_knee; double valve; ...; } gdData;
void gd_data_init(gdData* d);
typedef enum gdSimMethod { GD_SIM_RK8PD = 0, GD_SIM_RKF45, ... } gdSimMethod;
typedef struct gdSimSettings { double duration; double rate; gdSimMethod method; double abs_tol;
  double rel_tol; double h_init; long max_steps; ...; } gdSimSettings;
extern const gdSimSettings gd_simulate_default_settings;
typedef struct gdSimSample { double time; double q[2]; double qd[2]; double qdd[2];
  double tau_hip; double tau_knee; double tau_damper; double valve; double energy[2]; }
  gdSimSample;
gdStatus gd_simulate_alloc(const gdModel* m, gdData* d, const gdSimSettings* s,
                           gdSimSample** out, size_t* n);

/* io: tables, readers, C3D, GRF */
typedef int... gdUnit;
typedef struct gdColumn { char* name; gdUnit unit; double* v; } gdColumn;
typedef struct gdMeta { char* key; char* value; } gdMeta;
typedef struct gdTable { size_t nrows; size_t ncols; gdColumn* col; long* line; size_t nmeta;
  gdMeta* meta; char* source; char warning[]; ...; } gdTable;
void gd_table_free(gdTable* t);
const char* gd_unit_suffix(gdUnit u);
typedef enum gdFormat { GD_FORMAT_AUTO = 0, GD_FORMAT_CSV, GD_FORMAT_MOT, GD_FORMAT_TRC,
  GD_FORMAT_C3D, ... } gdFormat;
typedef enum gdCsvEmpty { GD_CSV_EMPTY_ERROR = 0, GD_CSV_EMPTY_NAN } gdCsvEmpty;
typedef struct gdCsvOptions { char delim; char comment; int header_rows; gdCsvEmpty empty;
  int allow_nonfinite; ...; } gdCsvOptions;
extern const gdCsvOptions gd_csv_default_options;
gdStatus gd_io_read(const char* path, gdFormat fmt, const gdCsvOptions* csv_opts, gdTable** out,
                    char* err, size_t err_sz);
typedef struct gdC3d gdC3d;
typedef struct gdC3dInfo { int point_count; double point_rate; long first_frame;
  long frame_count; double start_time; char point_units[]; double point_to_m;
  int analog_count; int analog_per_frame; double analog_rate; int event_count;
  int force_plate_count; int warning_count; ...; } gdC3dInfo;
typedef struct gdC3dEvent { const char* label; const char* context; const char* description;
  double time; } gdC3dEvent;
gdStatus gd_c3d_open(gdC3d** out, const char* path, char* err, size_t err_sz);
void gd_c3d_close(gdC3d* c);
const char* gd_c3d_warnings(const gdC3d* c);
const gdC3dInfo* gd_c3d_info(const gdC3d* c);
const char* gd_c3d_analog_label(const gdC3d* c, int i);
const char* gd_c3d_analog_units(const gdC3d* c, int i);
gdStatus gd_c3d_read_analog(const gdC3d* c, long first, long nsamples, double* out);
gdStatus gd_c3d_event(const gdC3d* c, int i, gdC3dEvent* out);
gdStatus gd_c3d_points_table(const gdC3d* c, int markers_only, gdTable** out, char* err,
                             size_t err_sz);
double gd_c3d_body_mass(const gdC3d* c);
typedef struct gdGrf { size_t n; double rate_hz; double t0; double* force; double* cop;
  double* free_moment; int side; int up_axis; char source[]; ...; } gdGrf;
void gd_grf_free(gdGrf* g);
typedef struct gdGrfOptions { double threshold_N; int up_axis; } gdGrfOptions;
extern const gdGrfOptions gd_grf_default_options;
int gd_grf_gtk_plates(const gdTable* t, int* plates, int max);
gdStatus gd_grf_from_gtk(gdGrf* g, const gdTable* t, int plate, double threshold_N, char* err,
                         size_t err_sz);
gdStatus gd_grf_read(const char* path, const gdGrfOptions* opts, gdGrf feet[2], char* err,
                     size_t err_sz);

/* trial/kinetics.h */
typedef enum gdMarkerSide { GD_MARKERS_RIGHT = 0, GD_MARKERS_LEFT = 1 } gdMarkerSide;
typedef struct gdMarkerSettings { gdMarkerSide side; ...; } gdMarkerSettings;
typedef struct gdKineticsSettings { gdMarkerSettings markers; const char* heel; const char* toe;
  double body_mass; gdAnthroTable table; gdSex sex; double cutoff_hz; double force_cutoff_hz;
  int order; double contact_threshold_N; double gravity; } gdKineticsSettings;
extern const gdKineticsSettings gd_kinetics_default_settings;
#define GD_NE_NJOINT ...
#define GD_NE_NSEG ...
typedef struct gdKinetics { size_t n; double rate_hz; double* time; double* angle_rad[];
  double* angvel_rad_s[]; double* moment_Nm[]; double* moment_Nm_per_kg[]; double* force_N[];
  double* power_W[]; double* power_W_per_kg[]; double* grf_N; double* cop_m;
  unsigned char* contact; size_t first; size_t last; double cutoff_hz; double force_cutoff_hz;
  double body_mass; gdSegment seg[]; char hip_name[]; char knee_name[]; char ankle_name[];
  char heel_name[]; char toe_name[]; char grf_source[]; long filled; ...; } gdKinetics;
gdStatus gd_kinetics_compute(gdKinetics* res, const gdTable* t, const gdGrf* g,
                             const gdKineticsSettings* s, char* err, size_t err_sz);
void gd_kinetics_free(gdKinetics* k);

/* gyro/gait.h, gait_read.h */
typedef enum gdEventType { GD_EVENT_HS = 0, GD_EVENT_TO = 1, GD_EVENT_MS = 2 } gdEventType;
typedef struct gdEvent { double time; long index; gdEventType type; int side; } gdEvent;
typedef struct gdStride { int side; long hs; long to; long ms; long next_hs; double hs_time;
  double to_time; double ms_time; double next_hs_time; int bout; unsigned flags; } gdStride;
typedef struct gdTemporal { int side; double hs_time; double stride_time; double stance;
  double swing; double stance_pct; double swing_pct; double cadence; double step_time;
  double double_support; double double_support_pct; int bout; unsigned flags; } gdTemporal;
typedef struct gdGaitInput { const double* gyro[2][3]; int naxes[2][3]; size_t n; double t0;
  double rate_hz; int axis_given; double axis[3]; } gdGaitInput;
typedef struct gdGaitSettings { int events_from; ...; } gdGaitSettings;
extern const gdGaitSettings gd_gait_default_settings;
gdStatus gd_gait_set_toe_offs(gdGaitSettings* s, int choice);
int gd_gait_toe_offs_parse(const char* name);
const char* gd_gait_toe_off_marker_str(int marker);
typedef struct gdGaitResult { double* w[2][3]; int event_segment[2]; int toe_off_marker[2]; size_t n; double t0;
  double rate_hz; gdEvent* ev; size_t nev; gdStride* st; size_t nst; gdTemporal* tp;
  double* net_rot; int nbout; size_t n_turn; double still_s; ...; } gdGaitResult;
gdStatus gd_gait_analyze(gdGaitResult* r, const gdGaitInput* in, const gdGaitSettings* s);
typedef struct gdGaitAcc { const double* acc[2][3]; } gdGaitAcc;
gdStatus gd_gait_analyze_acc(gdGaitResult* r, const gdGaitInput* in, const gdGaitAcc* acc,
                             const gdGaitSettings* s);
void gd_gait_free(gdGaitResult* r);
typedef struct gdGaitReadOptions { double rate_hz; int axis; int flip; double max_gap_s;
  double min_duration_s; int threads; ...; } gdGaitReadOptions;
extern const gdGaitReadOptions gd_gait_read_default_options;
typedef struct gdGaitRecording { gdGaitInput in; double* acc[2][3]; size_t rows; int resampled;
  char note[]; ...; } gdGaitRecording;
gdStatus gd_gait_read(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt,
                      char* err, size_t err_sz);
void gd_gait_recording_free(gdGaitRecording* rec);
typedef struct gdSensorMap { ...; } gdSensorMap;
gdStatus gd_gait_map_read(const char* path, gdSensorMap* m, char* err, size_t err_sz);
gdStatus gd_gait_read_map(gdGaitRecording* rec, const char* const* paths, size_t npaths,
                          const gdSensorMap* map, const gdGaitReadOptions* opt, char* err,
                          size_t err_sz);
gdStatus gd_gait_read_analyze_csv(gdGaitResult* r, gdGaitRecording* rec, const char* path,
                                  const gdSensorMap* map, const gdGaitReadOptions* opt,
                                  const gdGaitSettings* s, int* analysed, char* err,
                                  size_t err_sz);
/* gyro/spatial.h, zupt.h */
typedef struct gdSpatialSettings { ...; } gdSpatialSettings;
extern const gdSpatialSettings gd_spatial_human_settings;
typedef struct gdSpatial { int side; double stride_time; double stride_length; double velocity;
  ...; } gdSpatial;
typedef struct gdSpatialInput { const double* thigh_rate[2]; const double* shank_rate[2];
  double thigh_length[2]; double shank_length[2]; size_t n; double t0; double rate_hz;
  } gdSpatialInput;
gdStatus gd_spatial_compute(gdSpatial* res, const gdStride* st, size_t nst,
                            const gdSpatialInput* in, const gdSpatialSettings* s);
void gd_spatial_init(gdSpatial* res, const gdStride* st, size_t nst);
typedef struct gdZuptSettings { ...; } gdZuptSettings;
gdStatus gd_zupt_gait(gdSpatial* res, size_t* count, const gdGaitResult* r,
                      const gdGaitRecording* rec, const gdZuptSettings* s);

/* core/control.h, io/controller_json.h, core/filter.h */
typedef double... gdReal;
typedef enum gdCtrlType { GD_CTRL_PASSIVE = 0, GD_CTRL_PAPER, GD_CTRL_GEYER, GD_CTRL_IMPEDANCE,
  GD_CTRL_PD, GD_NCTRLTYPE } gdCtrlType;
#define GD_NCTRLSTATE ...
typedef struct gdCtrlSettings { int type; gdReal sample_rate; gdReal thigh_length;
  gdReal shank_length; gdReal body_weight; gdReal k_flex; ...; } gdCtrlSettings;
extern const gdCtrlSettings gd_ctrl_default_settings;
gdStatus gd_ctrl_check(const gdCtrlSettings* s, char* err, size_t err_sz);
const char* gd_ctrl_state_str(int state);
const char* gd_ctrl_type_str(int type);
gdStatus gd_ctrl_load_json(gdCtrlSettings* s, const char* path, char* err, size_t err_sz);
gdStatus gd_ctrl_parse_json(gdCtrlSettings* s, const char* text, const char* name, char* err,
                            size_t err_sz);
gdStatus gd_filter_derivative(double* res, const double* t, const double* x, size_t n);

/* trial/control_run.h: a controller over a recording (`gaitdyn control`) */
typedef struct gdCtrlSignals { size_t n; const double* time; const double* thigh;
  const double* thigh_rate; const double* knee; const double* knee_rate; const double* ankle;
  const double* ankle_rate; const double* load; const double* knee_ref; } gdCtrlSignals;
typedef struct gdCtrlRun { size_t n; double rate_hz; double* time; double* knee_torque;
  double* hip_torque; double* ankle_torque; double* leg_angle; double* leg_rate;
  double* leg_length; double* alpha_target; int* state; int* changed; unsigned* saturated;
  long transitions; long in_state[]; double peak_knee_torque; long saturated_samples; ...; }
  gdCtrlRun;
gdStatus gd_ctrl_run(gdCtrlRun* res, const gdCtrlSettings* s, const gdCtrlSignals* in,
                     char* err, size_t err_sz);
void gd_ctrl_run_free(gdCtrlRun* res);

/* trial/swing.h */
typedef struct gdFoot { double ankle_height; double toe; double heel; } gdFoot;
typedef enum gdHipInput { GD_HIP_PD = 0, GD_HIP_RECORDED, GD_HIP_CONTROLLER, GD_NHIPINPUT }
  gdHipInput;
typedef struct gdSwingSettings { double thigh0; double knee0; double thigh_rate0;
  double knee_rate0; double valve; int add_damper; int substeps; double stop_k; double stop_b;
  double t_max; int hip; double hip_target; double hip_kp; double hip_kd; double hip_max;
  double speed; const double* hip_time; const double* hip_torque; size_t hip_n; gdFoot foot;
  double ground; ...; } gdSwingSettings;
extern const gdSwingSettings gd_swing_default_settings;
typedef struct gdSwingResult { int end; double swing_time; double min_clearance;
  double toe_off_clearance; double t_min_clearance; double leg_angle_hs; double knee_angle_hs;
  double knee_max; double peak_knee_torque; double peak_knee_power; double knee_work;
  double hip_work; double stop_work; double damper_energy; double energy_change;
  double peak_hip_torque; long steps; int scraped; ...; } gdSwingResult;
typedef struct gdSwingSample { double time; double thigh; double knee; double thigh_rate;
  double knee_rate; double leg_angle; double leg_rate; double leg_length; double clearance;
  double knee_torque; double damper_torque; double hip_torque; int state; ...; } gdSwingSample;
gdStatus gd_swing_check(const gdSwingSettings* s, char* err, size_t err_sz);
gdStatus gd_swing_run(const gdModel* m, const gdSwingSettings* s, const gdCtrlSettings* cs,
  gdSwingResult* res, gdSwingSample* traj, size_t cap, size_t* n, char* err, size_t err_sz);
const char* gd_swing_end_str(int end);

/* trial/tune.h §1: a swing with the thigh prescribed; core/damper.h */
extern const gdDamper gd_damper_default;
#define GD_TUNE_MAX_POINTS ...
typedef enum gdTuneSchedule { GD_TUNE_SINGLE = 0, GD_TUNE_FLEX_EXT, GD_TUNE_POINTS }
  gdTuneSchedule;
typedef struct gdTuneSettings { int schedule; int npoints; double rate_hz; double stop_k;
  double stop_b; double tol; int max_evals; gdFoot foot; double ground; int end_at_extension;
  ...; } gdTuneSettings;
extern const gdTuneSettings gd_tune_default_settings;
typedef struct gdTuneSwing { double t_to; double t_hs; double dt; int sub; size_t nsteps;
  size_t ntarget; double* target; double* target_rate; double* need_torque; double knee0;
  double knee_rate0; double target_peak; double t_target_peak; double positive_work;
  double negative_work; ...; } gdTuneSwing;
typedef struct gdTuneFigures { double rms; double peak; double t_peak; double peak_error;
  double t_peak_error; double knee_end; double min_clearance; double damper_energy; ...; }
  gdTuneFigures;
gdStatus gd_tune_swing_prepare(gdTuneSwing* sw, const gdTrial* tr, const gdModel* m,
  double t_to, double t_hs, const gdTuneSettings* s, char* err, size_t err_sz);
void gd_tune_swing_free(gdTuneSwing* sw);
gdStatus gd_tune_simulate(const gdModel* m, const gdTuneSwing* sw, const gdTuneSettings* s,
  const double* u, gdTuneFigures* fig, double* knee, char* err, size_t err_sz);

/* app/analyze.h */
typedef enum gdMvtSex { GD_MVT_MALE = 0, GD_MVT_FEMALE, ... } gdMvtSex;
typedef enum gdMvtAgeGroup { GD_MVT_AGE_18_25 = 0, GD_MVT_AGE_55_65, GD_MVT_AGE_65_PLUS, ... }
  gdMvtAgeGroup;
typedef struct gdMvtSubject { gdMvtSex sex; gdMvtAgeGroup age; double mass; double height; }
  gdMvtSubject;
#define GD_ANALYZE_MAX_SPEEDS ...
typedef struct gdAnalyzeSettings { gdTrialSettings trial; gdMvtSubject subject; int n_speeds;
  double speeds[]; int n_strides; const char* grf_path; double body_mass_kg;
  const char* map_path; int hs_impact; int threads; int events_from; int toe_offs; ...; } gdAnalyzeSettings;
extern const gdAnalyzeSettings gd_analyze_default_settings;
typedef struct gdAnalyzeSummary { int synthetic; int n_inputs; int n_gyro_inputs;
  int n_strides[2]; double knee_peak_torque; int n_kinetics; int n_clean_strides[2];
  char first_file[]; ...; } gdAnalyzeSummary;
gdStatus gd_analyze(const gdModel* m, const char* const* inputs, size_t ninputs,
  const char* outdir, const gdAnalyzeSettings* s, gdAnalyzeSummary* summary, char* err,
  size_t err_sz);
"""

SOURCE = r"""
#include "gaitdyn/gaitdyn.h"
#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/c3d_grf.h"
#include "gaitdyn/io/grf.h"
#include "gaitdyn/io/grf_read.h"
#include "gaitdyn/io/grf_table.h"
#include "gaitdyn/io/model_json.h"
#include "gaitdyn/trial/trial.h"
#include "gaitdyn/trial/kinetics.h"
#include "gaitdyn/trial/simulate.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/zupt.h"
#include "gaitdyn/app/analyze.h"
#include "gaitdyn/core/control.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/io/controller_json.h"
#include "gaitdyn/trial/swing.h"
#include "gaitdyn/trial/tune.h"
#include "gaitdyn/core/damper.h"
#include "gaitdyn/trial/control_run.h"
"""


def make_ffi():
    ffi = cffi.FFI()
    ffi.cdef(CDEF)
    ffi.set_source("gaitdyn._gaitdyn_cffi", SOURCE)
    return ffi


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: build_ffi.py OUT.c")
    make_ffi().emit_c_code(sys.argv[1])
