/* SPDX-License-Identifier: MIT */
/* The armbench plugin ABI: observers and controllers built apart from armbench, loaded at run
 * time from a shared library (armbench run SCENARIO --plugin ./libmy_obs.so).
 *
 * Plain C (C99 and C++), so a plugin may be written in C, C++ or anything that exports a C
 * symbol. A library exports one function,
 *
 *     const armbench_plugin* armbench_plugin_entry(void);
 *
 * returning a description with static storage: the ABI version it was built for, its own
 * version string and its observer and controller kinds. armbench calls it once, at load time,
 * and refuses a library built for another ARMBENCH_PLUGIN_ABI_VERSION (exit 2, naming the file
 * and both versions). Every kind declares its parameters with the built-ins' rules (types,
 * bounds, a scalar filling every joint of a per-joint vector, defaults); armbench validates a
 * scenario's values before the plugin sees them, with the same one-line errors.
 *
 * Life of one plugin object (one per run and thread; objects never share state):
 *   create(setup)      once at load: may allocate; NULL + a message in setup->error = bad input
 *   reset(q_meas0)     once before the first tick: may allocate
 *   update(...)        once per control tick: real-time, no allocation, no I/O; returns NULL
 *                      (ok) or a string with static storage saying why it cannot go on, which
 *                      stops the run (exit 3) naming the plugin
 *   destroy            once at the end
 * A non-finite output stops the run the same way. Vectors are arrays of n doubles in joint
 * order; matrices n x n doubles (mass matrices are symmetric, so row- and column-major agree).
 */
#ifndef ARMBENCH_PLUGIN_H_
#define ARMBENCH_PLUGIN_H_

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a struct below changes layout or meaning. */
#define ARMBENCH_PLUGIN_ABI_VERSION 1

/* The name of the one exported function. */
#define ARMBENCH_PLUGIN_ENTRY_NAME "armbench_plugin_entry"

#if defined(__GNUC__)
#define ARMBENCH_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define ARMBENCH_PLUGIN_EXPORT
#endif

/* ---- parameters (the built-ins' ParamKind and ParamRule, src/plugins/params.h) ---- */
typedef enum {
  ARMBENCH_PARAM_NUMBER = 0, /* one real number */
  ARMBENCH_PARAM_VECTOR = 1, /* per joint: a JSON array of n numbers, or one number for all */
  ARMBENCH_PARAM_BOOL = 2,
  ARMBENCH_PARAM_STRING = 3
} armbench_param_kind;

typedef enum {
  ARMBENCH_RULE_ANY = 0,              /* any finite number */
  ARMBENCH_RULE_POSITIVE = 1,         /* > 0 */
  ARMBENCH_RULE_NON_NEGATIVE = 2,     /* >= 0 */
  ARMBENCH_RULE_OPEN_UNIT = 3,        /* in (0, 1) */
  ARMBENCH_RULE_UNIT_INTERVAL = 4,    /* in (0, 1] */
  ARMBENCH_RULE_POSITIVE_INT = 5,     /* an integer >= 1 */
  ARMBENCH_RULE_NON_NEGATIVE_INT = 6  /* an integer >= 0 */
} armbench_param_rule;

typedef struct {
  const char* name;
  int kind;     /* armbench_param_kind */
  int rule;     /* armbench_param_rule (numbers and vectors) */
  int required; /* 1: no default, the scenario must give it */
  /* Default of a number, of every joint of a vector, of a bool (0 or 1). */
  double default_number;
  const char* default_string; /* default of a string */
  const char* meaning;        /* one line, shown by `armbench list` */
  int has_max;                /* 1: numbers must also be <= max */
  double max;
  const char* const* choices; /* strings: allowed values, NULL-terminated; NULL = any */
} armbench_param_spec;

/* A validated value, in the order the kind declared its parameters. Valid during create only:
 * copy what you keep. */
typedef struct {
  double number;        /* NUMBER; BOOL as 0 or 1 */
  const double* vector; /* VECTOR: n values */
  const char* string;   /* STRING */
} armbench_param_value;

/* ---- what a plugin object gets at load ---- */
typedef struct armbench_nominal armbench_nominal; /* opaque: the plugin's own model of the arm */

/* The plugin's nominal dynamics (by default the plant's MJCF and friction; the scenario's
 * `nominal` block changes it), evaluated on its own scratch storage: allocation-free, callable
 * from update. q, qd, y: n doubles in; outputs: n (or n x n) doubles written. */
typedef struct {
  armbench_nominal* self;
  void (*mass_matrix)(armbench_nominal* self, const double* q, double* M); /* M(q), n x n */
  /* x = M(q)^-1 y */
  void (*solve_mass)(armbench_nominal* self, const double* q, const double* y, double* x);
  /* C(q, qd) qd + G(q) */
  void (*bias)(armbench_nominal* self, const double* q, const double* qd, double* out);
  void (*gravity)(armbench_nominal* self, const double* q, double* out); /* G(q) */
  /* friction torque f(qd) of the model (the observer paper's eq. (2) plus MJCF damping) */
  void (*friction)(armbench_nominal* self, const double* qd, double* out);
  /* acc = -M^-1(q) (C(q, qd) qd + G(q) + f(qd)) (observer paper eq. (A.2)); also M(q) into
   * M when M is not NULL, at no extra cost. */
  void (*free_acceleration)(armbench_nominal* self, const double* q, const double* qd,
                            double* acc, double* M);
} armbench_dynamics;

typedef struct {
  int n;                          /* number of joints */
  double dt;                      /* control period [s] */
  const char* const* joint_names; /* n names */
  const double* tau_max;          /* n torque limits of the plant [N m] */
  const armbench_param_value* params; /* param_count values, in declaration order */
  int param_count;
  armbench_dynamics dynamics; /* valid for the object's whole life */
  /* Where create writes why it failed (a NUL-terminated line, at most error_size bytes). */
  char* error;
  size_t error_size;
} armbench_setup;

/* ---- observers ---- */
typedef struct {
  double t;                  /* time of this tick [s] */
  const double* q_meas;      /* measured joint angles [rad] */
  const double* tau_applied; /* actuator torque applied over the last period, clamped [N m] */
} armbench_observer_input;

typedef struct {
  const char* kind;    /* scenario observers[i].kind */
  const char* summary; /* one line for `armbench list` */
  const armbench_param_spec* params;
  int param_count;
  void* (*create)(const armbench_setup* setup);
  void (*destroy)(void* self);
  void (*reset)(void* self, const double* q_meas0);
  /* Advance one control period; write the torque estimate tau_hat [N m] and the velocity
   * estimate qd_hat [rad/s] (n each). NULL = ok, else why it cannot go on. */
  const char* (*update)(void* self, const armbench_observer_input* in, double* tau_hat,
                        double* qd_hat);
} armbench_observer_kind;

/* ---- controllers ---- */
typedef struct {
  double t;             /* time of this tick [s] */
  const double* q_meas; /* measured joint angles [rad] */
  const double* q_ref;  /* reference angle [rad] */
  const double* qd_ref; /* reference velocity [rad/s] */
  const double* qdd_ref; /* reference acceleration [rad/s^2] */
} armbench_control_input;

typedef struct {
  const char* kind;    /* scenario controller.kind */
  const char* summary; /* one line for `armbench list` */
  const armbench_param_spec* params;
  int param_count;
  void* (*create)(const armbench_setup* setup);
  void (*destroy)(void* self);
  void (*reset)(void* self, const double* q_meas0);
  /* One tick: write the commanded torque tau [N m] (n). NULL = ok, else why not. */
  const char* (*update)(void* self, const armbench_control_input* in, double* tau);
} armbench_controller_kind;

/* ---- the library ---- */
typedef struct {
  int abi_version;     /* ARMBENCH_PLUGIN_ABI_VERSION the library was built with */
  const char* version; /* the plugin's own version string, recorded in scenario.json */
  const armbench_observer_kind* observers;
  int observer_count;
  const armbench_controller_kind* controllers;
  int controller_count;
} armbench_plugin;

typedef const armbench_plugin* (*armbench_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* ARMBENCH_PLUGIN_H_ */
