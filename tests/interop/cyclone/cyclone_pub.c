/* cyclone_pub: a Cyclone DDS publisher into a LeanGuard pipeline (docs/interop.md).
 *   cyclone_pub replay --states FILE [--mode lockstep|realtime] [--domain N]
 *                      [--state-readers N] [--start-timeout S] [--lockstep-timeout S]
 *     Publishes every VehicleState row of FILE (a recorder's vehicle_state.csv) as recorded,
 *     stamps included, in the place of the plant. It first waits for N matched VehicleState
 *     readers (default 2: road_map and risk_estimator) and, in lockstep, a RiderWarning writer;
 *     lockstep then waits, like the plant, for the RiderWarning answering each state (same
 *     vehicle and source_seq) before the next; realtime paces the rows by their simulation time.
 *   cyclone_pub command --vehicle ID --from S --until S --accel A --valid S
 *                       [--command-readers N] [--start-timeout S] [--mode lockstep|realtime]
 *                       [--domain N]
 *     An external rider: answers every VehicleState of vehicle ID whose simulation time lies in
 *     [from, until] with a RiderCommand overriding the longitudinal channel with A m/s^2, valid
 *     for S seconds. Its VehicleState reader exists only once N RiderCommand readers (default 1:
 *     the plant) have matched its writer: a volatile writer gives a reader it learns of later
 *     none of the commands sent before, and a plant waiting for this VehicleState reader
 *     (--state-readers) cannot start before. Then prints "cyclone_pub: ready"; runs until
 *     SIGINT/SIGTERM.
 * CYCLONEDDS_URI must name a loopback configuration. Exit: 0 done (replay: every state
 * published and, in lockstep, answered; command: stopped by a signal), 1 DDS error, file error
 * or lockstep timeout, 2 bad arguments. */
#define _POSIX_C_SOURCE 200809L
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "RiderCommand.h"
#include "RiderWarning.h"
#include "VehicleState.h"
#include "lgcy.h"

static int usage(void) {
  fprintf(stderr,
          "usage: cyclone_pub replay --states FILE [--mode lockstep|realtime] [--domain N]\n"
          "                          [--state-readers N] [--start-timeout S] "
          "[--lockstep-timeout S]\n"
          "       cyclone_pub command --vehicle ID --from S --until S --accel A --valid S\n"
          "                           [--command-readers N] [--start-timeout S]\n"
          "                           [--mode lockstep|realtime] [--domain N]\n");
  return 2;
}

static bool parse_double(const char *text, double *value) {
  char *end = NULL;
  *value = strtod(text, &end);
  return end != text && *end == '\0';
}

static bool parse_uint(const char *text, uint32_t *value) {
  char *end = NULL;
  const unsigned long v = strtoul(text, &end, 10);
  if (end == text || *end != '\0' || v > UINT32_MAX) return false;
  *value = (uint32_t)v;
  return true;
}

static dds_entity_t make_endpoint(dds_entity_t participant, int type, lgcy_mode mode,
                                  bool writer) {
  const lgcy_type *t = &lgcy_types[type];
  const dds_entity_t topic = lgcy_create_topic(participant, type);
  if (topic < 0) {
    fprintf(stderr, "cyclone_pub: topic %s: %s\n", t->topic, dds_strretcode(topic));
    return topic;
  }
  dds_qos_t *qos = lgcy_qos(type, mode, writer);
  const dds_entity_t e = writer ? dds_create_writer(participant, topic, qos, NULL)
                                : dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (e < 0) {
    fprintf(stderr, "cyclone_pub: %s of %s: %s\n", writer ? "writer" : "reader", t->topic,
            dds_strretcode(e));
  }
  return e;
}

/* Takes every warning queued; true when one answers (vehicle, seq). */
static bool answered(dds_entity_t warnings, uint32_t vehicle, uint64_t seq) {
  enum { kBatch = 16 };
  bool found = false;
  for (;;) {
    void *samples[kBatch];
    dds_sample_info_t infos[kBatch];
    memset(samples, 0, sizeof samples);
    const dds_return_t n = dds_take(warnings, samples, infos, kBatch, kBatch);
    if (n <= 0) return found;
    for (dds_return_t i = 0; i < n; ++i) {
      const leanguard_msg_RiderWarning *w = samples[i];
      if (infos[i].valid_data && w->vehicle_id == vehicle && w->header.source_seq == seq)
        found = true;
    }
    dds_return_loan(warnings, samples, n);
    if (n < kBatch) return found;
  }
}

static void sleep_until_ns(int64_t deadline_ns) {
  struct timespec ts;
  ts.tv_sec = (time_t)(deadline_ns / 1000000000);
  ts.tv_nsec = (long)(deadline_ns % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) != 0 && !lgcy_stop_requested) {
  }
}

static int replay(dds_entity_t participant, const char *states_file, lgcy_mode mode,
                  uint32_t state_readers, double start_timeout_s, double lockstep_timeout_s) {
  lgcy_csv csv;
  if (!lgcy_csv_read(&csv, LGCY_VEHICLE_STATE, states_file)) return 1;
  int status = 0;
  const dds_entity_t writer = make_endpoint(participant, LGCY_VEHICLE_STATE, mode, true);
  const dds_entity_t warnings = make_endpoint(participant, LGCY_WARNING, mode, false);
  if (writer < 0 || warnings < 0) {
    lgcy_csv_free(&csv);
    return 1;
  }
  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_waitset_attach(waitset, dds_create_readcondition(warnings, DDS_ANY_STATE), 0);

  const dds_time_t start_deadline = dds_time() + (dds_duration_t)(start_timeout_s * 1e9);
  for (;;) {
    dds_publication_matched_status_t pm;
    dds_subscription_matched_status_t sm;
    dds_get_publication_matched_status(writer, &pm);
    dds_get_subscription_matched_status(warnings, &sm);
    if (pm.current_count >= state_readers && (mode == LGCY_REALTIME || sm.current_count >= 1))
      break;
    if (lgcy_stop_requested) goto done;
    if (dds_time() >= start_deadline) {
      fprintf(stderr,
              "cyclone_pub: %" PRIu32 " of %" PRIu32
              " VehicleState readers and %" PRIu32 " RiderWarning writers matched within %g s\n",
              pm.current_count, state_readers, sm.current_count, start_timeout_s);
      status = 1;
      goto done;
    }
    dds_sleepfor(DDS_MSECS(10));
  }

  size_t published = 0, answers = 0;
  double first_sim_time = 0.0;
  int64_t start_ns = 0;
  for (size_t i = 0; i < csv.n_lines && !lgcy_stop_requested; ++i) {
    leanguard_msg_VehicleState state;
    memset(&state, 0, sizeof state);
    if (!lgcy_csv_parse(&csv, LGCY_VEHICLE_STATE, i, &state)) {
      status = 1;
      break;
    }
    if (mode == LGCY_REALTIME) {
      if (i == 0) {
        first_sim_time = state.header.source_stamp.sim_time_s;
        start_ns = lgcy_monotonic_ns();
      }
      sleep_until_ns(start_ns +
                     (int64_t)((state.header.source_stamp.sim_time_s - first_sim_time) * 1e9));
    }
    const dds_return_t rc = dds_write(writer, &state);
    if (rc != DDS_RETCODE_OK) {
      fprintf(stderr, "cyclone_pub: dds_write of state %" PRIu64 ": %s\n",
              state.header.source_seq, dds_strretcode(rc));
      status = 1;
      break;
    }
    ++published;
    if (mode != LGCY_LOCKSTEP) continue;
    const dds_time_t deadline = dds_time() + (dds_duration_t)(lockstep_timeout_s * 1e9);
    bool done = false;
    while (!done && !lgcy_stop_requested) {
      done = answered(warnings, state.vehicle_id, state.header.source_seq);
      if (done) break;
      if (dds_time() >= deadline) {
        fprintf(stderr,
                "cyclone_pub: lockstep: no RiderWarning for vehicle %" PRIu32 " seq %" PRIu64
                " within %g s\n",
                state.vehicle_id, state.header.source_seq, lockstep_timeout_s);
        status = 1;
        goto done;
      }
      dds_attach_t triggered;
      dds_waitset_wait(waitset, &triggered, 1, DDS_MSECS(50));
    }
    if (done) ++answers;
  }
  dds_wait_for_acks(writer, DDS_SECS(2));
  printf("cyclone_pub: replayed %zu of %zu states, %zu answered\n", published, csv.n_lines,
         answers);

done:
  lgcy_csv_free(&csv);
  return status;
}

static int command(dds_entity_t participant, lgcy_mode mode, uint32_t vehicle, double from_s,
                   double until_s, double accel, double valid_s, uint32_t command_readers,
                   double start_timeout_s) {
  const dds_entity_t writer = make_endpoint(participant, LGCY_RIDER_COMMAND, mode, true);
  if (writer < 0) return 1;
  const dds_time_t start_deadline = dds_time() + (dds_duration_t)(start_timeout_s * 1e9);
  for (;;) {
    dds_publication_matched_status_t pm;
    dds_get_publication_matched_status(writer, &pm);
    if (pm.current_count >= command_readers) break;
    if (lgcy_stop_requested) return 0;
    if (dds_time() >= start_deadline) {
      fprintf(stderr,
              "cyclone_pub: %" PRIu32 " of %" PRIu32 " RiderCommand readers matched within %g s\n",
              pm.current_count, command_readers, start_timeout_s);
      return 1;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  const dds_entity_t states = make_endpoint(participant, LGCY_VEHICLE_STATE, mode, false);
  if (states < 0) return 1;
  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_waitset_attach(waitset, dds_create_readcondition(states, DDS_ANY_STATE), 0);
  printf("cyclone_pub: ready (vehicle %" PRIu32 ", %g m/s^2 for t in [%g, %g] s)\n", vehicle,
         accel, from_s, until_s);
  fflush(stdout);
  size_t sent = 0;
  int status = 0;
  while (!lgcy_stop_requested && status == 0) {
    dds_attach_t triggered;
    dds_waitset_wait(waitset, &triggered, 1, DDS_MSECS(100));
    enum { kBatch = 16 };
    void *samples[kBatch];
    dds_sample_info_t infos[kBatch];
    memset(samples, 0, sizeof samples);
    const dds_return_t n = dds_take(states, samples, infos, kBatch, kBatch);
    for (dds_return_t i = 0; i < n && status == 0; ++i) {
      const leanguard_msg_VehicleState *s = samples[i];
      const double t = s->header.source_stamp.sim_time_s;
      if (!infos[i].valid_data || s->vehicle_id != vehicle || t < from_s || t > until_s) continue;
      leanguard_msg_RiderCommand c;
      memset(&c, 0, sizeof c);
      c.vehicle_id = vehicle;
      /* An answer's provenance (docs/system.md, "Stamps"): the state's seq and incarnation, its
       * publication stamp as the source, our own publication stamp. */
      c.header.source_seq = s->header.source_seq;
      c.header.source_incarnation = s->header.source_incarnation;
      c.header.source_stamp = s->header.publish_stamp;
      c.header.source_stamp.sim_time_s = t;
      c.header.publish_stamp.sim_time_s = t;
      c.header.publish_stamp.monotonic_ns = lgcy_monotonic_ns();
      c.header.publish_stamp.realtime_ns = lgcy_realtime_ns();
      c.override_longitudinal = true;
      c.longitudinal_accel_mps2 = accel;
      c.valid_for_s = valid_s;
      const dds_return_t rc = dds_write(writer, &c);
      if (rc != DDS_RETCODE_OK) {
        fprintf(stderr, "cyclone_pub: dds_write of a command: %s\n", dds_strretcode(rc));
        status = 1;
      }
      ++sent;
    }
    if (n > 0) dds_return_loan(states, samples, n);
  }
  dds_wait_for_acks(writer, DDS_SECS(1));
  printf("cyclone_pub: %zu commands sent\n", sent);
  return status;
}

int main(int argc, char **argv) {
  if (argc < 2) return usage();
  const char *verb = argv[1];
  const bool is_replay = strcmp(verb, "replay") == 0;
  if (!is_replay && strcmp(verb, "command") != 0) return usage();
  const char *states_file = NULL;
  lgcy_mode mode = LGCY_LOCKSTEP;
  uint32_t domain = lgcy_default_domain(), state_readers = 2, command_readers = 1, vehicle = 0;
  double start_timeout = 30.0, lockstep_timeout = 5.0;
  double from = 0.0, until = 0.0, accel = 0.0, valid = 0.0;
  bool have_vehicle = false, have_from = false, have_until = false, have_accel = false,
       have_valid = false;
  for (int i = 2; i < argc; ++i) {
    const char *arg = argv[i];
    if (i + 1 >= argc) return usage();
    const char *value = argv[++i];
    bool ok = true;
    if (strcmp(arg, "--mode") == 0) {
      ok = lgcy_parse_mode(value, &mode);
    } else if (strcmp(arg, "--domain") == 0) {
      ok = lgcy_parse_domain(value, &domain);
    } else if (is_replay && strcmp(arg, "--states") == 0) {
      states_file = value;
    } else if (is_replay && strcmp(arg, "--state-readers") == 0) {
      ok = parse_uint(value, &state_readers);
    } else if (!is_replay && strcmp(arg, "--command-readers") == 0) {
      ok = parse_uint(value, &command_readers);
    } else if (strcmp(arg, "--start-timeout") == 0) {
      ok = parse_double(value, &start_timeout) && start_timeout > 0;
    } else if (is_replay && strcmp(arg, "--lockstep-timeout") == 0) {
      ok = parse_double(value, &lockstep_timeout) && lockstep_timeout > 0;
    } else if (!is_replay && strcmp(arg, "--vehicle") == 0) {
      ok = have_vehicle = parse_uint(value, &vehicle);
    } else if (!is_replay && strcmp(arg, "--from") == 0) {
      ok = have_from = parse_double(value, &from);
    } else if (!is_replay && strcmp(arg, "--until") == 0) {
      ok = have_until = parse_double(value, &until);
    } else if (!is_replay && strcmp(arg, "--accel") == 0) {
      ok = have_accel = parse_double(value, &accel);
    } else if (!is_replay && strcmp(arg, "--valid") == 0) {
      ok = have_valid = parse_double(value, &valid) && valid > 0;
    } else {
      ok = false;
    }
    if (!ok) return usage();
  }
  if (is_replay ? states_file == NULL
                : !(have_vehicle && have_from && have_until && have_accel && have_valid))
    return usage();

  lgcy_install_stop();
  const dds_entity_t participant = lgcy_participant("cyclone_pub", domain);
  if (participant < 0) return 1;
  const int status = is_replay ? replay(participant, states_file, mode, state_readers,
                                        start_timeout, lockstep_timeout)
                               : command(participant, mode, vehicle, from, until, accel, valid,
                                         command_readers, start_timeout);
  dds_delete(participant);
  return status;
}
