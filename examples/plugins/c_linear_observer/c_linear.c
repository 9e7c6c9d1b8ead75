/* SPDX-License-Identifier: MIT */
/* `c_linear`: the built-in `linear` observer (observer paper eq. (40), the third-order
 * observer of eq. (5) with every exponent 1) ported to the plain C ABI of armbench/plugin.h.
 * Same state, same explicit Euler step and the same arithmetic in the same order as
 * src/observers/third_order_observer.cc, so a run gives the built-in's numbers bit for bit:
 *
 *   e1     = q - th1~
 *   th1~' = th2~ + k1 e1
 *   th2~' = th3~ + g(sat_N(th1~), sat_N(th2~)) + k2 e1      (g of eq. (A.2))
 *   th3~' = k3 e1
 *   tau_hat = M(sat_N(th1~_k)) th3~_{k+1},  qd_hat = th2~_{k+1}
 *
 * Defaults are the paper's section 4.2 gains (k1 = 400, k2 = 120000, k3 = 8000000, N = 10). */
#include <armbench/plugin.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
  int n;
  double dt, n_sat;
  double *k1, *k2, *k3;                   /* per joint gains */
  double *th1, *th2, *th3;                /* observer state */
  double *sat1, *sat2, *g, *M;            /* scratch, sized once */
  armbench_dynamics dyn;
} CLinear;

static const armbench_param_spec kParams[] = {
    {"k1", ARMBENCH_PARAM_VECTOR, ARMBENCH_RULE_POSITIVE, 0, 400.0, NULL,
     "gain k1 (th1~ injection)", 0, 0, NULL},
    {"k2", ARMBENCH_PARAM_VECTOR, ARMBENCH_RULE_POSITIVE, 0, 120000.0, NULL,
     "gain k2 (th2~ injection)", 0, 0, NULL},
    {"k3", ARMBENCH_PARAM_VECTOR, ARMBENCH_RULE_POSITIVE, 0, 8000000.0, NULL,
     "gain k3 (th3~ injection)", 0, 0, NULL},
    {"N", ARMBENCH_PARAM_NUMBER, ARMBENCH_RULE_POSITIVE, 0, 10.0, NULL,
     "bound N of sat_N applied to th1~ [rad] and th2~ [rad/s] inside g (Definition 2)", 0, 0,
     NULL},
};

static double SatN(double x, double n) { return x > n ? n : (x < -n ? -n : x); }

static void Destroy(void* self) {
  CLinear* o = (CLinear*)self;
  if (!o) return;
  free(o->k1);
  free(o);
}

static void* Create(const armbench_setup* s) {
  int n = s->n, i;
  CLinear* o = (CLinear*)calloc(1, sizeof(CLinear));
  if (!o) return NULL;
  o->n = n;
  o->dt = s->dt;
  o->n_sat = s->params[3].number;
  o->dyn = s->dynamics;
  /* one block: k1 k2 k3 th1 th2 th3 sat1 sat2 g (n each), M (n x n) */
  o->k1 = (double*)calloc((size_t)(9 * n + n * n), sizeof(double));
  if (!o->k1) {
    snprintf(s->error, s->error_size, "out of memory");
    free(o);
    return NULL;
  }
  o->k2 = o->k1 + n;
  o->k3 = o->k2 + n;
  o->th1 = o->k3 + n;
  o->th2 = o->th1 + n;
  o->th3 = o->th2 + n;
  o->sat1 = o->th3 + n;
  o->sat2 = o->sat1 + n;
  o->g = o->sat2 + n;
  o->M = o->g + n;
  for (i = 0; i < n; ++i) {
    o->k1[i] = s->params[0].vector[i];
    o->k2[i] = s->params[1].vector[i];
    o->k3[i] = s->params[2].vector[i];
  }
  return o;
}

static void Reset(void* self, const double* q0) {
  CLinear* o = (CLinear*)self;
  int i;
  for (i = 0; i < o->n; ++i) {
    o->th1[i] = q0[i];
    o->th2[i] = 0;
    o->th3[i] = 0;
  }
}

static const char* Update(void* self, const armbench_observer_input* in, double* tau_hat,
                          double* qd_hat) {
  CLinear* o = (CLinear*)self;
  const int n = o->n;
  int i, j;
  for (i = 0; i < n; ++i) {
    o->sat1[i] = SatN(o->th1[i], o->n_sat);
    o->sat2[i] = SatN(o->th2[i], o->n_sat);
  }
  /* g(sat_N(th1~), sat_N(th2~)) of eq. (A.2) and M at the same angle, one evaluation */
  o->dyn.free_acceleration(o->dyn.self, o->sat1, o->sat2, o->g, o->M);
  for (i = 0; i < n; ++i) {
    const double e1 = in->q_meas[i] - o->th1[i];
    /* explicit Euler, eq. (40); each line reads the old value of the state it uses */
    o->th1[i] += o->dt * (o->th2[i] + o->k1[i] * e1);
    o->th2[i] += o->dt * (o->th3[i] + o->g[i] + o->k2[i] * e1);
    o->th3[i] += o->dt * (o->k3[i] * e1);
  }
  /* tau_hat = M th3~, summed over j in order (as Eigen's matrix-vector product does) */
  for (i = 0; i < n; ++i) {
    double s = 0;
    for (j = 0; j < n; ++j) s += o->M[j * n + i] * o->th3[j];
    tau_hat[i] = s;
    qd_hat[i] = o->th2[i];
  }
  return NULL;
}

static const armbench_observer_kind kObservers[] = {
    {"c_linear", "linear third-order observer, eq. (40), ported to the C ABI", kParams,
     (int)(sizeof(kParams) / sizeof(kParams[0])), Create, Destroy, Reset, Update},
};

static const armbench_plugin kPlugin = {ARMBENCH_PLUGIN_ABI_VERSION, "c_linear 1.0", kObservers,
                                        1, NULL, 0};

ARMBENCH_PLUGIN_EXPORT const armbench_plugin* armbench_plugin_entry(void) { return &kPlugin; }
