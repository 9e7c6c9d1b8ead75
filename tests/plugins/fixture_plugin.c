/* SPDX-License-Identifier: MIT */
/* Misbehaving plugins for tests/plugin_host/test_plugins.cc, one library per FIXTURE_* definition
 * (tests/CMakeLists.txt): each breaks exactly one rule armbench must catch. */
#include <armbench/plugin.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
  int n, ticks;
} Fixture;

static const armbench_param_spec kParams[] = {
    {"fail_after", ARMBENCH_PARAM_NUMBER, ARMBENCH_RULE_NON_NEGATIVE_INT, 0, 100.0, NULL,
     "ticks before the misbehaviour", 0, 0, NULL},
};

static void* Create(const armbench_setup* s) {
#ifdef FIXTURE_CREATE_FAILS
  snprintf(s->error, s->error_size, "fixture refuses %d joints", s->n);
  return NULL;
#else
  Fixture* f = (Fixture*)calloc(1, sizeof(Fixture));
  f->n = s->n;
  f->ticks = (int)s->params[0].number;
  return f;
#endif
}
static void Destroy(void* self) { free(self); }
static void Reset(void* self, const double* q0) { (void)self, (void)q0; }
static const char* Update(void* self, const armbench_observer_input* in, double* tau_hat,
                          double* qd_hat) {
  Fixture* f = (Fixture*)self;
  int i;
  (void)in;
  for (i = 0; i < f->n; ++i) tau_hat[i] = qd_hat[i] = 0;
  if (f->ticks-- > 0) return NULL;
#ifdef FIXTURE_NAN
  tau_hat[0] = NAN;
  return NULL;
#else
  return "fixture gives up";
#endif
}

#ifdef FIXTURE_CLASH
#define KIND "linear" /* a built-in's kind */
#else
#define KIND "fixture_obs"
#endif

static const armbench_observer_kind kObservers[] = {
    {KIND, "test fixture", kParams, 1, Create, Destroy, Reset, Update}};

#ifdef FIXTURE_OTHER_ABI
#define ABI (ARMBENCH_PLUGIN_ABI_VERSION + 1)
#else
#define ABI ARMBENCH_PLUGIN_ABI_VERSION
#endif

static const armbench_plugin kPlugin = {ABI, "fixture 0", kObservers, 1, NULL, 0};

#ifdef FIXTURE_NO_ENTRY
ARMBENCH_PLUGIN_EXPORT const armbench_plugin* not_the_entry(void) { return &kPlugin; }
#else
ARMBENCH_PLUGIN_EXPORT const armbench_plugin* armbench_plugin_entry(void) { return &kPlugin; }
#endif
