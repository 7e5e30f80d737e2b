/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: C3D motion-capture file reader (read only).
 *
 * A C3D file is a sequence of 512-byte blocks: a header block, a parameter
 * section (groups and typed, multi-dimensional parameters) and the data
 * (per frame: every point as X, Y, Z and a residual/camera word, then the
 * analog samples of that frame). Three processor encodings exist, named by
 * byte 4 of the first parameter block: 84 Intel (little-endian IEEE),
 * 85 DEC (little-endian integers, VAX F-floats), 86 SGI/MIPS (big-endian
 * IEEE). A negative POINT:SCALE means the data are floats; otherwise they
 * are int16 values multiplied by POINT:SCALE (c3d.org, "The C3D File Format
 * User Guide", ch. 2-4).
 *
 * The reader is an opaque handle (libsndfile style): gd_c3d_open() parses and
 * validates the whole file once (every size and pointer bounds-checked;
 * malformed or truncated input gives GD_ERR_FORMAT and a message, never an
 * over-read), then the gd_c3d_read_* functions copy data into caller-owned
 * buffers. The handle is immutable after opening; the library never prints.
 *
 * Units: point coordinates are returned in the file's POINT:UNITS (usually
 * mm) and gdC3dInfo.point_to_m converts them to metres; analog values in
 * ANALOG:UNITS per channel; force-plate output is SI (N, N·m, m), lab frame.
 * Frame indices are 0-based from the header's first frame; frame f is at
 * time start_time + f / point_rate, analog sample k at start_time +
 * k / analog_rate (docs/c3d.md).
 *
 * What cannot be trusted is refused; what can be repaired is read and said in
 * gd_c3d_warnings (the reader never prints). */
#ifndef GAITDYN_C3D_H
#define GAITDYN_C3D_H

#include <stddef.h>

#include "gaitdyn/io/io.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gdC3d gdC3d;

/* processor type stored in the parameter section (83 + 1/2/3) */
typedef enum gdC3dProcessor {
  GD_C3D_INTEL = 84, /* little-endian, IEEE floats */
  GD_C3D_DEC = 85,   /* little-endian integers, DEC (VAX F) floats */
  GD_C3D_MIPS = 86   /* big-endian (SGI/MIPS), IEEE floats */
} gdC3dProcessor;

/* parameter data types (byte 1 of the parameter's type field) */
typedef enum gdC3dType {
  GD_C3D_CHAR = -1,
  GD_C3D_BYTE = 1,
  GD_C3D_INT16 = 2,
  GD_C3D_FLOAT = 4
} gdC3dType;

/* summary of an opened file */
typedef struct gdC3dInfo {
  gdC3dProcessor processor; /* 84 Intel, 85 DEC, 86 SGI/MIPS */
  int is_float;             /* 1 when POINT:SCALE < 0 (float data) */
  double point_scale;       /* POINT:SCALE (file units per int16 count) */
  int point_count;          /* POINT:USED */
  double point_rate;        /* frames per second (Hz) */
  long first_frame;         /* header first frame (1-based, as stored) */
  long frame_count;         /* frames read (the whole frames present when the data section is
                               shorter than declared: see gd_c3d_warnings) */
  double start_time;        /* s, time of the first frame: (first_frame - 1) / rate, 0 when the
                               first frame is numbered 0 (docs/c3d.md: time convention) */
  char point_units[8];      /* POINT:UNITS, e.g. "mm" ("" if absent) */
  double point_to_m;        /* metres per point unit (0.001 for mm; 1 if unknown) */
  int analog_count;         /* ANALOG:USED channels */
  int analog_per_frame;     /* analog samples per channel per point frame */
  double analog_rate;       /* Hz (= point_rate * analog_per_frame) */
  int event_count;          /* EVENT group events (header events if none) */
  int force_plate_count;    /* FORCE_PLATFORM:USED */
  int group_count;          /* parameter groups */
  int param_count;          /* parameters (all groups) */
  int header_param_block;   /* header byte 1: first parameter block (1-based) */
  int param_blocks;         /* parameter section size in 512-byte blocks */
  int data_start;           /* first data block (1-based) */
  int max_gap;              /* header: maximum interpolation gap, frames */
  int warning_count;        /* lines in gd_c3d_warnings (what the reader repaired) */
} gdC3dInfo;

/* one parameter, decoded to host representation (pointers owned by the
 * handle, valid until gd_c3d_close) */
typedef struct gdC3dParam {
  const char* group;       /* group name as stored ("" if the group is missing) */
  const char* name;        /* parameter name as stored */
  const char* description; /* description ("" if none) */
  int group_id;            /* 1..127 */
  gdC3dType type;          /* CHAR, BYTE, INT16 or FLOAT */
  int locked;              /* 1 when the name length was stored negative */
  int ndim;                /* 0..7 (0 = scalar) */
  int dim[7];              /* dimensions, first varies fastest */
  size_t count;            /* number of elements (product of dims; 1 if scalar) */
  const double* values;    /* numeric types: count values (int16 as signed) */
  const char* text;        /* CHAR: count bytes, not NUL-terminated */
} gdC3dParam;

/* one event */
typedef struct gdC3dEvent {
  const char* label;       /* EVENT:LABELS ("Foot Strike"), trimmed */
  const char* context;     /* EVENT:CONTEXTS ("Left"/"Right"/"General"), "" if none */
  const char* description; /* EVENT:DESCRIPTIONS, "" if none */
  double time;             /* s, EVENT:TIMES minutes*60 + seconds */
} gdC3dEvent;

/* one force platform's geometry, lab frame, point units */
typedef struct gdC3dPlate {
  int type;              /* FORCE_PLATFORM:TYPE 1-4 (1: Fx Fy Fz Px Py Tz, COP given; 2: Fx Fy Fz
                            Mx My Mz; 3: Kistler 8 channels; 4: 2 through CAL_MATRIX) */
  int channel[8];        /* 0-based analog channel of each plate signal, -1 if unused */
  double corners[4][3];  /* FORCE_PLATFORM:CORNERS, point units */
  double origin[3];      /* FORCE_PLATFORM:ORIGIN, plate frame, point units (z <= 0) */
  double cal[6][6];      /* type 4: calibration matrix (identity otherwise) */
  double moment_to_Nm;   /* N·m per unit of the moment channels: from their ANALOG:UNITS
                            ("Nmm" 0.001, "Nm" 1, otherwise N x point unit), corrected by
                            1000x when the declared unit puts the centre of pressure far
                            outside the plate while the other keeps it on the plate
                            (Vicon 370 files label N·mm channels "Nm"); type 1: of Tz */
  int complete;          /* 1 when every channel is within ANALOG:USED and (type 4) CAL_MATRIX is
                            [6,6,n]; gd_c3d_read_plate refuses an incomplete plate */
  double cop_to_m;       /* type 1: metres per unit of the Px, Py channels (their ANALOG:UNITS
                            when a length, else the point unit) */
} gdC3dPlate;

/* Open and fully parse a C3D file. On success *out is a new handle (free with
 * gd_c3d_close). err (nullable, err_sz bytes) receives "file: byte N: what".
 * Returns GD_ERR_IO (cannot read), GD_ERR_FORMAT (malformed, truncated,
 * absurd sizes), GD_ERR_NOMEM, GD_ERR_ARG. */
GD_API gdStatus gd_c3d_open(gdC3d** out, const char* path, char* err, size_t err_sz);

/* Same from a memory buffer of size bytes (copied; buf may be freed after
 * the call). name (nullable) is used in messages. */
GD_API gdStatus gd_c3d_open_memory(gdC3d** out, const void* buf, size_t size, const char* name,
                                   char* err, size_t err_sz);

/* Free a handle (NULL is accepted). */
GD_API void gd_c3d_close(gdC3d* c);

/* The path (or memory name) the handle was opened with, for messages. */
GD_API const char* gd_c3d_name(const gdC3d* c);

/* What the reader repaired, one line per repair ("" when nothing): a
 * parameter section running past its declared block count but ending before
 * the data start (read in full); a parameter whose dimensions overrun its
 * record (dropped; refused when the data cannot be decoded without it); a
 * data section holding fewer whole frames than declared (the frames present
 * are read). Valid until gd_c3d_close. */
GD_API const char* gd_c3d_warnings(const gdC3d* c);

/* Summary of the file; never NULL for a valid handle. */
GD_API const gdC3dInfo* gd_c3d_info(const gdC3d* c);

/* Group i (0 <= i < group_count): its name, and optionally its description,
 * id (positive) and locked flag. Returns NULL when i is out of range. */
GD_API const char* gd_c3d_group(const gdC3d* c, int i, const char** description, int* id,
                                int* locked);

/* Parameter i (0 <= i < param_count) in file order, or NULL. */
GD_API const gdC3dParam* gd_c3d_param_at(const gdC3d* c, int i);

/* Parameter GROUP:NAME (case-insensitive), or NULL when absent. */
GD_API const gdC3dParam* gd_c3d_param(const gdC3d* c, const char* group, const char* name);

/* Element i of a CHAR parameter seen as an array of dim[0]-wide strings,
 * trailing blanks and NULs removed, into buf (always NUL-terminated).
 * Returns GD_ERR_ARG when p is not CHAR or i is out of range. */
GD_API gdStatus gd_c3d_param_string(const gdC3dParam* p, size_t i, char* buf, size_t buf_sz);

/* Label of point i (POINT:LABELS, LABELS2, ...; "" when missing), trimmed. */
GD_API const char* gd_c3d_point_label(const gdC3d* c, int i);

/* Index of the point whose label equals name (case-insensitive; a label
 * "PREFIX:NAME" also matches NAME), or -1. */
GD_API int gd_c3d_point_find(const gdC3d* c, const char* name);

/* Copy nframes frames from frame first (0-based) of all points into xyz
 * (nframes*point_count*3, [frame][point][xyz], point units). Invalid points
 * (residual word < 0) are NaN. residual (nullable, nframes*point_count)
 * receives the residual in point units (-1 when invalid); cameras (nullable,
 * nframes*point_count) the camera mask (bits 0-6). GD_ERR_ARG on range. */
GD_API gdStatus gd_c3d_read_points(const gdC3d* c, long first, long nframes, double* xyz,
                                   double* residual, int* cameras);

/* Label and units (ANALOG:LABELS / UNITS; "" when missing) of channel i. */
GD_API const char* gd_c3d_analog_label(const gdC3d* c, int i);
GD_API const char* gd_c3d_analog_units(const gdC3d* c, int i);

/* Copy nsamples analog samples from sample first (0-based; analog sample
 * k belongs to frame k / analog_per_frame) into out (nsamples*analog_count,
 * [sample][channel]) as (raw - OFFSET) * SCALE * GEN_SCALE, in ANALOG:UNITS. */
GD_API gdStatus gd_c3d_read_analog(const gdC3d* c, long first, long nsamples, double* out);

/* Event i, sorted by time (0 <= i < event_count). */
GD_API gdStatus gd_c3d_event(const gdC3d* c, int i, gdC3dEvent* out);

/* Geometry of force plate i (0 <= i < force_plate_count). */
GD_API gdStatus gd_c3d_plate(const gdC3d* c, int i, gdC3dPlate* out);

/* Force, moment about the plate's surface centre, and centre of pressure of
 * plate i for nsamples analog samples from sample first, in the lab frame:
 * force (N) and moment (N·m) as recorded by the plate (nsamples*3 each,
 * nullable), cop (m, nullable; NaN where |Fz| < fz_min N). Types 2 and 4 (6
 * channels Fx Fy Fz Mx My Mz; type 4 through CAL_MATRIX), 3 (Kistler, 8
 * channels) and 1 (Fx Fy Fz Px Py Tz: the COP from the surface centre in the
 * plate frame and the free moment; the moment returned is that wrench's
 * moment about the surface centre); another type gives GD_ERR_UNSUPPORTED,
 * an incomplete plate (gdC3dPlate.complete 0) GD_ERR_FORMAT. Moment channels are
 * converted with their ANALOG:UNITS ("Nmm" -> 0.001). The force is the
 * plate's as stored: for the writers of the c3d.org samples the force of the
 * ground on the foot (vertical component up). */
GD_API gdStatus gd_c3d_read_plate(const gdC3d* c, int i, long first, long nsamples,
                                  double fz_min, double* force, double* moment, double* cop);

/* Point trajectories as a new gdTable (free with gd_table_free): columns
 * "frame" (the file's frame numbers), "time_s" (start_time + index / rate:
 * (frame_number - 1) / rate, or frame_number / rate when the first frame is 0),
 * then per point LABEL the triple "LABEL_x_<u>", "LABEL_y_<u>", "LABEL_z_<u>"
 * with u the POINT:UNITS (mm, cm or m; mm when absent or unknown), invalid
 * samples NaN. Labels are made unique and blanks become '_'. markers_only:
 * 1 leaves out the points that POINT:ANGLES, FORCES, MOMENTS, POWERS and
 * SCALARS name (Plug-in Gait outputs stored as points); 0 keeps them with
 * names "LABEL_x" etc. (no unit suffix: their units are not lengths).
 * Metadata: DataRate, Units, source, and c3d_warnings (gd_c3d_warnings joined
 * by "; ") when the reader repaired something. GD_ERR_NOMEM, GD_ERR_NODATA
 * (no point). */
GD_API gdStatus gd_c3d_points_table(const gdC3d* c, int markers_only, gdTable** out, char* err,
                                    size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_C3D_H */
