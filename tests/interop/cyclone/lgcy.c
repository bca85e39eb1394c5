#define _POSIX_C_SOURCE 200809L
#include "lgcy.h"

#include <errno.h>
#include <inttypes.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ComponentHealth.h"
#include "PlantTruth.h"
#include "RiderCommand.h"
#include "RiderWarning.h"
#include "RiskAssessment.h"
#include "RoadHorizon.h"
#include "RoadPosition.h"
#include "VehicleState.h"
#include "leanguard_idl/contract.h"

/* Enums are read as int: idlc's C enums have the size of one. */
_Static_assert(sizeof(leanguard_msg_MatchStatus) == sizeof(int), "enum size");
_Static_assert(sizeof(leanguard_msg_HealthState) == sizeof(int), "enum size");

#define LABELS(array) array, sizeof(array) / sizeof(array[0])
static const char *const kMatchStatus[] = {"MATCH_ON_MAP", "MATCH_OFF_MAP",
                                           "MATCH_NOT_INITIALIZED"};
static const char *const kRiskStatus[] = {"RISK_OK", "RISK_NO_ADMISSIBLE_LEAN",
                                          "RISK_INVALID_INPUT"};
static const char *const kHorizonStatus[] = {"HORIZON_OK", "HORIZON_MISSING", "HORIZON_STALE",
                                             "HORIZON_SHORT"};
static const char *const kWarningLevel[] = {"WARNING_NONE", "WARNING_LOW", "WARNING_MEDIUM",
                                            "WARNING_STRONG", "WARNING_UNAVAILABLE"};
static const char *const kWarningCause[] = {"CAUSE_NONE", "CAUSE_CURRENT_LEAN",
                                            "CAUSE_CURVE_AHEAD", "CAUSE_LONGITUDINAL_DEMAND"};
static const char *const kUnavailableReason[] = {
    "REASON_NONE", "REASON_RISK_MISSING", "REASON_STATE_MISSING", "REASON_HORIZON_MISSING",
    "REASON_INVALID_INPUT"};
static const char *const kLossOfControl[] = {"LOC_NONE", "LOC_CAPSIZE", "LOC_SLIDE_FRONT",
                                             "LOC_SLIDE_REAR", "LOC_ROAD_DEPARTURE"};
static const char *const kHealthState[] = {"HEALTH_STARTING", "HEALTH_RUNNING", "HEALTH_DEGRADED",
                                           "HEALTH_STOPPING"};

#define F(T, column, member, kind) {column, offsetof(T, member), kind, NULL, 0, 0}
#define E(T, column, member, labels) {column, offsetof(T, member), LGCY_ENUM, LABELS(labels), 0}
#define S(T, column, member) \
  {column, offsetof(T, member), LGCY_STR, NULL, 0, sizeof(((T *)0)->member)}
#define D(T, member) F(T, #member, member, LGCY_F64)
/* The eight header rows, after the key (components/fields/header.hpp's names). */
#define HEADER(T)                                                                   \
  F(T, "source_seq", header.source_seq, LGCY_U64),                                  \
      F(T, "source_incarnation", header.source_incarnation, LGCY_U64),              \
      F(T, "source_sim_time_s", header.source_stamp.sim_time_s, LGCY_F64),          \
      F(T, "source_monotonic_ns", header.source_stamp.monotonic_ns, LGCY_I64),      \
      F(T, "source_realtime_ns", header.source_stamp.realtime_ns, LGCY_I64),        \
      F(T, "publish_sim_time_s", header.publish_stamp.sim_time_s, LGCY_F64),        \
      F(T, "publish_monotonic_ns", header.publish_stamp.monotonic_ns, LGCY_I64),    \
      F(T, "publish_realtime_ns", header.publish_stamp.realtime_ns, LGCY_I64)
#define VEHICLE_HEADER(T) F(T, "vehicle_id", vehicle_id, LGCY_U32), HEADER(T)

#define VS leanguard_msg_VehicleState
static const lgcy_field kVehicleState[] = {
    VEHICLE_HEADER(VS),       D(VS, x_m),          D(VS, y_m),
    D(VS, yaw_rad),           D(VS, speed_mps),    D(VS, lateral_speed_mps),
    D(VS, yaw_rate_radps),    D(VS, ax_mps2),      D(VS, ay_mps2),
    D(VS, roll_rad),          D(VS, roll_rate_radps), D(VS, chest_lean_rad),
    D(VS, chest_lean_rate_radps), D(VS, steer_rad),
};

#define RP leanguard_msg_RoadPosition
static const lgcy_field kRoadPosition[] = {
    VEHICLE_HEADER(RP),
    E(RP, "status", status, kMatchStatus),
    D(RP, s_m),
    D(RP, lateral_offset_m),
    D(RP, heading_error_rad),
    D(RP, curvature_1pm),
    D(RP, dcurvature_1pm2),
    D(RP, bank_rad),
    D(RP, grade_rad),
    D(RP, mu_x_map),
    D(RP, mu_y_map),
    D(RP, speed_limit_mps),
    D(RP, road_width_m),
    F(RP, "horizon_seq", horizon_seq, LGCY_U64),
};

#define RH leanguard_msg_RoadHorizon
static const lgcy_field kRoadHorizon[] = {
    VEHICLE_HEADER(RH),
    F(RH, "horizon_seq", horizon_seq, LGCY_U64),
    F(RH, "first_index", first_index, LGCY_I64),
    D(RH, ds_m),
    D(RH, road_length_m),
};
#define HS leanguard_msg_HorizonSample
static const lgcy_field kHorizonSample[] = {
    D(HS, curvature_1pm), D(HS, dcurvature_1pm2), D(HS, bank_rad),        D(HS, grade_rad),
    D(HS, mu_x_map),      D(HS, mu_y_map),        D(HS, speed_limit_mps), D(HS, road_width_m),
};

#define RA leanguard_msg_RiskAssessment
static const lgcy_field kRisk[] = {
    VEHICLE_HEADER(RA),
    E(RA, "status", status, kRiskStatus),
    E(RA, "horizon_status", horizon_status, kHorizonStatus),
    D(RA, mu_x_map),
    D(RA, mu_y_map),
    D(RA, phi_equ_rad),
    D(RA, phi_min_rad),
    D(RA, phi_max_rad),
    D(RA, util_equ_front),
    D(RA, util_equ_rear),
    D(RA, util_now_front),
    D(RA, util_now_rear),
    D(RA, margin_rad),
    F(RA, "exceedance_ahead", exceedance_ahead, LGCY_BOOL),
    D(RA, exceed_distance_m),
    D(RA, exceed_time_s),
    D(RA, peak_util),
    D(RA, peak_distance_m),
    D(RA, safe_speed_mps),
    D(RA, required_decel_mps2),
    D(RA, s_m),
    D(RA, speed_mps),
    F(RA, "hazard_ahead", hazard_ahead, LGCY_BOOL),
    D(RA, hazard_start_s_m),
    D(RA, hazard_end_s_m),
    D(RA, hazard_binding_s_m),
    D(RA, hazard_safe_speed_mps),
    D(RA, envelope_low_mps),
    D(RA, envelope_medium_mps),
    D(RA, envelope_strong_mps),
    D(RA, hazard_required_decel_mps2),
    D(RA, ax_mps2),
};

#define RW leanguard_msg_RiderWarning
static const lgcy_field kWarning[] = {
    VEHICLE_HEADER(RW),
    E(RW, "level", level, kWarningLevel),
    E(RW, "cause", cause, kWarningCause),
    E(RW, "unavailable_reason", unavailable_reason, kUnavailableReason),
    D(RW, recommended_speed_mps),
    D(RW, binding_distance_m),
    D(RW, time_to_binding_s),
    D(RW, level_since_s),
    F(RW, "level_changes", level_changes, LGCY_U32),
    F(RW, "heartbeat", heartbeat, LGCY_BOOL),
    F(RW, "has_recommendation", has_recommendation, LGCY_BOOL),
    D(RW, hazard_start_s_m),
    D(RW, hazard_end_s_m),
    D(RW, hazard_distance_m),
    D(RW, hazard_end_distance_m),
};

#define PT leanguard_msg_PlantTruth
#define TYRE(side)                                                                         \
  F(PT, #side "_vertical_load_n", side.vertical_load_n, LGCY_F64),                         \
      F(PT, #side "_lateral_force_n", side.lateral_force_n, LGCY_F64),                     \
      F(PT, #side "_longitudinal_force_n", side.longitudinal_force_n, LGCY_F64),           \
      F(PT, #side "_slip_angle_rad", side.slip_angle_rad, LGCY_F64),                       \
      F(PT, #side "_mu_x_true", side.mu_x_true, LGCY_F64),                                 \
      F(PT, #side "_mu_y_true", side.mu_y_true, LGCY_F64),                                 \
      F(PT, #side "_utilization", side.utilization, LGCY_F64)
static const lgcy_field kPlantTruth[] = {
    VEHICLE_HEADER(PT),
    TYRE(front),
    TYRE(rear),
    E(PT, "first_event", first_event, kLossOfControl),
    D(PT, first_event_time_s),
};

#define RC leanguard_msg_RiderCommand
static const lgcy_field kRiderCommand[] = {
    VEHICLE_HEADER(RC),
    F(RC, "override_steer", override_steer, LGCY_BOOL),
    F(RC, "override_longitudinal", override_longitudinal, LGCY_BOOL),
    F(RC, "override_chest", override_chest, LGCY_BOOL),
    D(RC, steer_rad),
    D(RC, longitudinal_accel_mps2),
    D(RC, chest_lean_cmd_rad),
    D(RC, valid_for_s),
};

#define CH leanguard_msg_ComponentHealth
static const lgcy_field kHealth[] = {
    F(CH, "contract_version", contract_version, LGCY_U32),
    F(CH, "contract_hash", contract_hash, LGCY_U64),
    S(CH, "component_name", component_name),
    F(CH, "instance_id", instance_id, LGCY_U32),
    HEADER(CH),
    E(CH, "state", state, kHealthState),
    F(CH, "pid", pid, LGCY_U32),
    S(CH, "host", host),
    D(CH, uptime_s),
    F(CH, "vehicles", vehicles, LGCY_U32),
    F(CH, "samples_in", samples_in, LGCY_U64),
    F(CH, "samples_out", samples_out, LGCY_U64),
    F(CH, "samples_dropped", samples_dropped, LGCY_U64),
    F(CH, "deadline_misses", deadline_misses, LGCY_U64),
    D(CH, latency_p50_us),
    D(CH, latency_p99_us),
    D(CH, latency_max_us),
    D(CH, loop_jitter_p99_us),
    F(CH, "loop_overruns", loop_overruns, LGCY_U64),
    S(CH, "detail", detail),
};

#define TABLE(array) array, sizeof(array) / sizeof(array[0])
/* Topic and type names from the contract header generated from the same IDL
 * (cmake/LeanGuardContract.cmake): data topics leanguard/v<version>/..., each type named with
 * its hash, as LeanGuard's own endpoints (components/common/dds/topics.hpp). */
#define NAMES(type, topic) LEANGUARD_TOPIC_PREFIX_##type topic, LEANGUARD_TYPE_NAME_##type
const lgcy_type lgcy_types[LGCY_TYPE_COUNT] = {
    [LGCY_VEHICLE_STATE] = {NAMES(VehicleState, "vehicle_state"), "vehicle_state.csv",
                            &leanguard_msg_VehicleState_desc, TABLE(kVehicleState), true, false},
    [LGCY_ROAD_POSITION] = {NAMES(RoadPosition, "road_position"), "road_position.csv",
                            &leanguard_msg_RoadPosition_desc, TABLE(kRoadPosition), true, false},
    [LGCY_ROAD_HORIZON] = {NAMES(RoadHorizon, "road_horizon"), "road_horizon.csv",
                           &leanguard_msg_RoadHorizon_desc, TABLE(kRoadHorizon), false, true},
    [LGCY_RISK] = {NAMES(RiskAssessment, "risk"), "risk.csv", &leanguard_msg_RiskAssessment_desc,
                   TABLE(kRisk), true, false},
    [LGCY_WARNING] = {NAMES(RiderWarning, "warning"), "warning.csv",
                      &leanguard_msg_RiderWarning_desc, TABLE(kWarning), false, true},
    [LGCY_PLANT_TRUTH] = {NAMES(PlantTruth, "plant_truth"), "plant_truth.csv",
                          &leanguard_msg_PlantTruth_desc, TABLE(kPlantTruth), true, false},
    [LGCY_RIDER_COMMAND] = {NAMES(RiderCommand, "rider_command"), "rider_command.csv",
                            &leanguard_msg_RiderCommand_desc, TABLE(kRiderCommand), true, false},
    [LGCY_HEALTH] = {NAMES(ComponentHealth, "health"), "health.csv",
                     &leanguard_msg_ComponentHealth_desc, TABLE(kHealth), false, true},
};

dds_entity_t lgcy_create_topic(dds_entity_t participant, int type) {
  /* idlc's descriptor with the contract's type name: Cyclone takes the type name from the
   * descriptor, and matches on it (no type information on the wire). Its members are const:
   * initialised once per type into storage of its own, kept for the process's life. */
  static dds_topic_descriptor_t *named[LGCY_TYPE_COUNT];
  const lgcy_type *t = &lgcy_types[type];
  if (named[type] == NULL) {
    const dds_topic_descriptor_t *d = t->desc;
    const dds_topic_descriptor_t copy = {
        .m_size = d->m_size,
        .m_align = d->m_align,
        .m_flagset = d->m_flagset,
        .m_nkeys = d->m_nkeys,
        .m_typename = t->type_name,
        .m_keys = d->m_keys,
        .m_nops = d->m_nops,
        .m_ops = d->m_ops,
        .m_meta = d->m_meta,
        .type_information = d->type_information,
        .type_mapping = d->type_mapping,
        .restrict_data_representation = d->restrict_data_representation};
    named[type] = malloc(sizeof copy);
    if (named[type] == NULL) return DDS_RETCODE_OUT_OF_RESOURCES;
    memcpy(named[type], &copy, sizeof copy);
  }
  return dds_create_topic(participant, named[type], t->topic, NULL, NULL);
}

/* ---- CSV out ---------------------------------------------------------------------------- */

static void put_name_list(FILE *out, const lgcy_field *fields, size_t n, bool *first) {
  for (size_t i = 0; i < n; ++i) {
    if (!*first) fputc(',', out);
    *first = false;
    fputs(fields[i].name, out);
  }
}

void lgcy_write_header(FILE *out, int type) {
  const lgcy_type *t = &lgcy_types[type];
  bool first = true;
  put_name_list(out, t->fields, t->n_fields, &first);
  if (type == LGCY_ROAD_HORIZON) {
    fputs(",sample,s_m", out);
    put_name_list(out, kHorizonSample, sizeof kHorizonSample / sizeof kHorizonSample[0], &first);
  }
  fputc('\n', out);
}

static void put_string(FILE *out, const char *text) {
  if (strpbrk(text, ",\"\n") == NULL) {
    fputs(text, out);
    return;
  }
  fputc('"', out);
  for (const char *c = text; *c != '\0'; ++c) {
    if (*c == '"') fputc('"', out);
    fputc(*c, out);
  }
  fputc('"', out);
}

static void put_value(FILE *out, const lgcy_field *f, const void *sample) {
  const char *p = (const char *)sample + f->offset;
  switch (f->kind) {
    case LGCY_U32: {
      uint32_t v;
      memcpy(&v, p, sizeof v);
      fprintf(out, "%" PRIu32, v);
      break;
    }
    case LGCY_U64: {
      uint64_t v;
      memcpy(&v, p, sizeof v);
      fprintf(out, "%" PRIu64, v);
      break;
    }
    case LGCY_I64: {
      int64_t v;
      memcpy(&v, p, sizeof v);
      fprintf(out, "%" PRId64, v);
      break;
    }
    case LGCY_F64: {
      double v;
      memcpy(&v, p, sizeof v);
      fprintf(out, "%.17g", v);
      break;
    }
    case LGCY_BOOL: {
      bool v;
      memcpy(&v, p, sizeof v);
      fputc(v ? '1' : '0', out);
      break;
    }
    case LGCY_ENUM: {
      int v;
      memcpy(&v, p, sizeof v);
      fputs(v >= 0 && (size_t)v < f->n_labels ? f->labels[v] : "UNKNOWN", out);
      break;
    }
    case LGCY_STR: {
      /* Bounded: the array always holds its terminator, but do not trust a peer for it. */
      char text[256];
      size_t n = f->capacity < sizeof text ? f->capacity : sizeof text;
      memcpy(text, p, n);
      text[n - 1] = '\0';
      put_string(out, text);
      break;
    }
  }
}

static void put_values(FILE *out, const lgcy_field *fields, size_t n, const void *sample,
                       bool *first) {
  for (size_t i = 0; i < n; ++i) {
    if (!*first) fputc(',', out);
    *first = false;
    put_value(out, &fields[i], sample);
  }
}

size_t lgcy_write_rows(FILE *out, int type, const void *sample) {
  const lgcy_type *t = &lgcy_types[type];
  if (type != LGCY_ROAD_HORIZON) {
    bool first = true;
    put_values(out, t->fields, t->n_fields, sample, &first);
    fputc('\n', out);
    return 1;
  }
  const leanguard_msg_RoadHorizon *h = sample;
  for (uint32_t i = 0; i < h->samples._length; ++i) {
    bool first = true;
    put_values(out, t->fields, t->n_fields, sample, &first);
    /* The sample's s as the recorder computes it: (first_index + i) * ds_m in double. */
    fprintf(out, ",%" PRIu32 ",%.17g", i, (double)(h->first_index + (int64_t)i) * h->ds_m);
    put_values(out, kHorizonSample, sizeof kHorizonSample / sizeof kHorizonSample[0],
               &h->samples._buffer[i], &first);
    fputc('\n', out);
  }
  return h->samples._length;
}

/* ---- CSV in ----------------------------------------------------------------------------- */

/* Splits LINE in place at commas (no quoting: flat numeric types only). */
static size_t split(char *line, char **cells, size_t max) {
  size_t n = 0;
  char *cell = line;
  for (;;) {
    if (n == max) return n + 1;
    cells[n++] = cell;
    char *comma = strchr(cell, ',');
    if (comma == NULL) return n;
    *comma = '\0';
    cell = comma + 1;
  }
}

#define LGCY_MAX_COLUMNS 128

bool lgcy_csv_read(lgcy_csv *csv, int type, const char *path) {
  const lgcy_type *t = &lgcy_types[type];
  memset(csv, 0, sizeof *csv);
  FILE *in = fopen(path, "r");
  if (in == NULL) {
    fprintf(stderr, "%s: cannot read: %s\n", path, strerror(errno));
    return false;
  }
  char *line = NULL;
  size_t size = 0;
  ssize_t length;
  size_t capacity = 0;
  bool header = true, ok = true;
  while ((length = getline(&line, &size, in)) >= 0) {
    while (length > 0 && (line[length - 1] == '\n' || line[length - 1] == '\r')) line[--length] = '\0';
    if (header) {
      header = false;
      char *cells[LGCY_MAX_COLUMNS];
      const size_t n = split(line, cells, LGCY_MAX_COLUMNS);
      csv->column_of = calloc(t->n_fields, sizeof *csv->column_of);
      for (size_t f = 0; f < t->n_fields && ok; ++f) {
        csv->column_of[f] = -1;
        for (size_t c = 0; c < n && c < LGCY_MAX_COLUMNS; ++c) {
          if (strcmp(cells[c], t->fields[f].name) == 0) csv->column_of[f] = (int)c;
        }
        if (csv->column_of[f] < 0) {
          fprintf(stderr, "%s: no column %s\n", path, t->fields[f].name);
          ok = false;
        }
      }
      continue;
    }
    if (length == 0) continue;
    if (csv->n_lines == capacity) {
      capacity = capacity ? 2 * capacity : 1024;
      csv->lines = realloc(csv->lines, capacity * sizeof *csv->lines);
    }
    csv->lines[csv->n_lines++] = strdup(line);
  }
  free(line);
  fclose(in);
  if (header) {
    fprintf(stderr, "%s: empty\n", path);
    ok = false;
  }
  if (!ok) lgcy_csv_free(csv);
  return ok;
}

static bool parse_value(const lgcy_field *f, const char *text, void *sample) {
  char *p = (char *)sample + f->offset;
  char *end = NULL;
  errno = 0;
  switch (f->kind) {
    case LGCY_U32: {
      const unsigned long long v = strtoull(text, &end, 10);
      if (v > UINT32_MAX) return false;
      const uint32_t x = (uint32_t)v;
      memcpy(p, &x, sizeof x);
      break;
    }
    case LGCY_U64: {
      const uint64_t x = strtoull(text, &end, 10);
      memcpy(p, &x, sizeof x);
      break;
    }
    case LGCY_I64: {
      const int64_t x = strtoll(text, &end, 10);
      memcpy(p, &x, sizeof x);
      break;
    }
    case LGCY_F64: {
      const double x = strtod(text, &end);
      memcpy(p, &x, sizeof x);
      break;
    }
    case LGCY_BOOL: {
      if (strcmp(text, "0") != 0 && strcmp(text, "1") != 0) return false;
      const bool x = text[0] == '1';
      memcpy(p, &x, sizeof x);
      return true;
    }
    case LGCY_ENUM: {
      for (size_t i = 0; i < f->n_labels; ++i) {
        if (strcmp(text, f->labels[i]) == 0) {
          const int x = (int)i;
          memcpy(p, &x, sizeof x);
          return true;
        }
      }
      return false;
    }
    case LGCY_STR: {
      if (strlen(text) >= f->capacity) return false;
      memcpy(p, text, strlen(text) + 1);
      return true;
    }
  }
  return errno == 0 && end != NULL && end != text && *end == '\0';
}

bool lgcy_csv_parse(const lgcy_csv *csv, int type, size_t i, void *sample) {
  const lgcy_type *t = &lgcy_types[type];
  char *copy = strdup(csv->lines[i]);
  char *cells[LGCY_MAX_COLUMNS];
  const size_t n = split(copy, cells, LGCY_MAX_COLUMNS);
  bool ok = true;
  for (size_t f = 0; f < t->n_fields && ok; ++f) {
    const size_t c = (size_t)csv->column_of[f];
    if (c >= n || c >= LGCY_MAX_COLUMNS || !parse_value(&t->fields[f], cells[c], sample)) {
      fprintf(stderr, "row %zu: column %s: cannot parse '%s'\n", i + 2, t->fields[f].name,
              c < n && c < LGCY_MAX_COLUMNS ? cells[c] : "");
      ok = false;
    }
  }
  free(copy);
  return ok;
}

void lgcy_csv_free(lgcy_csv *csv) {
  for (size_t i = 0; i < csv->n_lines; ++i) free(csv->lines[i]);
  free(csv->lines);
  free(csv->column_of);
  memset(csv, 0, sizeof *csv);
}

/* ---- QoS and participant ---------------------------------------------------------------- */

dds_qos_t *lgcy_qos(int type, lgcy_mode mode, bool writer) {
  const lgcy_type *t = &lgcy_types[type];
  dds_qos_t *qos = dds_create_qos();
  const bool reliable = !t->per_sample || mode == LGCY_LOCKSTEP;
  dds_qset_reliability(qos, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(5));
  dds_qset_durability(qos, t->transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL
                                              : DDS_DURABILITY_VOLATILE);
  if (writer) {
    /* What the shipped writers offer: the warning's readers request it. The per-sample
       topics carry no deadline. */
    if (type == LGCY_WARNING) dds_qset_deadline(qos, DDS_MSECS(500));
    if (t->per_sample && mode == LGCY_LOCKSTEP) {
      dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    } else {
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    }
  } else {
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  }
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

uint32_t lgcy_default_domain(void) {
  uint32_t domain = 0;
  const char *env = getenv("LEANGUARD_DOMAIN");
  if (env != NULL && *env != '\0' && !lgcy_parse_domain(env, &domain)) {
    fprintf(stderr, "LEANGUARD_DOMAIN: '%s' is not a domain id (0-232)\n", env);
    exit(2);
  }
  return domain;
}

bool lgcy_parse_domain(const char *text, uint32_t *domain) {
  char *end = NULL;
  errno = 0;
  const unsigned long v = strtoul(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v > 232) return false;
  *domain = (uint32_t)v;
  return true;
}

bool lgcy_parse_mode(const char *text, lgcy_mode *mode) {
  if (strcmp(text, "lockstep") == 0) {
    *mode = LGCY_LOCKSTEP;
  } else if (strcmp(text, "realtime") == 0) {
    *mode = LGCY_REALTIME;
  } else {
    return false;
  }
  return true;
}

dds_entity_t lgcy_participant(const char *program, uint32_t domain) {
  const char *uri = getenv("CYCLONEDDS_URI");
  if (uri == NULL || *uri == '\0') {
    fprintf(stderr,
            "%s: CYCLONEDDS_URI is not set: Cyclone DDS's built-in configuration uses every "
            "interface and multicast; point it at a loopback configuration such as "
            "file://<repo>/config/dds/cyclonedds_loopback.xml (docs/interop.md)\n",
            program);
    return -1;
  }
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "%s: dds_create_participant on domain %" PRIu32 ": %s\n", program, domain,
            dds_strretcode(participant));
  }
  return participant;
}

volatile sig_atomic_t lgcy_stop_requested = 0;

static void on_stop(int signal_number) {
  (void)signal_number;
  lgcy_stop_requested = 1;
}

void lgcy_install_stop(void) {
  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, NULL);
  sigaction(SIGTERM, &action, NULL);
}

static int64_t clock_ns(clockid_t clock) {
  struct timespec ts;
  clock_gettime(clock, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

int64_t lgcy_monotonic_ns(void) {
  return clock_ns(CLOCK_MONOTONIC);
}

int64_t lgcy_realtime_ns(void) {
  return clock_ns(CLOCK_REALTIME);
}
