/* cyclone_sub: a Cyclone DDS subscriber to every LeanGuard topic, writing one CSV per topic into
 * --out DIR with the recorder's file names, columns and number format (lgcy.h), so that what a
 * second DDS vendor receives can be compared with the recorder's files byte for byte.
 *   cyclone_sub --out DIR [--mode lockstep|realtime] [--domain N] [--wait-for-pipeline]
 *   (until SIGINT/SIGTERM; CYCLONEDDS_URI must name a loopback configuration, docs/interop.md)
 * --wait-for-pipeline: print "cyclone_sub: ready" only once RoadPosition, RoadHorizon,
 * RiskAssessment and RiderWarning each have a matched writer (exit 1 after 10 s otherwise);
 * without it, once the readers exist.
 * --gate-plant: once the VehicleState and PlantTruth readers have each matched a writer (the
 * plant's), create one more VehicleState reader (best effort, keep last 1, never read) and print
 * "cyclone_sub: plant writers matched". A plant told to wait for that reader too (--state-readers)
 * publishes its first state only after Cyclone knows its writers: a volatile Cyclone reader drops
 * the samples that reach it before it has discovered their writer, and never asks for them again,
 * while a writer's own matched count says nothing about the reader's side.
 * Exit: 0 stopped by a signal, 1 DDS or file error, 2 bad arguments. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lgcy.h"

static int usage(void) {
  fprintf(stderr,
          "usage: cyclone_sub --out DIR [--mode lockstep|realtime] [--domain N] "
          "[--wait-for-pipeline] [--gate-plant]\n");
  return 2;
}

/* mkdir -p. */
static bool make_directories(const char *path) {
  char *copy = strdup(path);
  bool ok = true;
  for (char *p = copy + 1; ok; ++p) {
    if (*p != '/' && *p != '\0') continue;
    const char end = *p;
    *p = '\0';
    ok = mkdir(copy, 0755) == 0 || errno == EEXIST;
    *p = end;
    if (end == '\0') break;
  }
  free(copy);
  return ok;
}

typedef struct {
  dds_entity_t reader;
  FILE *file;
  size_t samples;
  size_t rows;
} topic_out;

static bool take_all(topic_out *t, int type) {
  enum { kBatch = 64 };
  void *samples[kBatch];
  dds_sample_info_t infos[kBatch];
  for (;;) {
    memset(samples, 0, sizeof samples);
    const dds_return_t n = dds_take(t->reader, samples, infos, kBatch, kBatch);
    if (n < 0) {
      fprintf(stderr, "cyclone_sub: dds_take on %s: %s\n", lgcy_types[type].topic,
              dds_strretcode(n));
      return false;
    }
    if (n == 0) return true;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      ++t->samples;
      t->rows += lgcy_write_rows(t->file, type, samples[i]);
    }
    dds_return_loan(t->reader, samples, n);
    if (n < kBatch) return true;
  }
}

static bool plant_writers_matched(const topic_out *topics) {
  static const int kPlant[] = {LGCY_VEHICLE_STATE, LGCY_PLANT_TRUTH};
  for (size_t i = 0; i < sizeof kPlant / sizeof kPlant[0]; ++i) {
    dds_subscription_matched_status_t s;
    if (dds_get_subscription_matched_status(topics[kPlant[i]].reader, &s) < 0 ||
        s.current_count == 0) {
      return false;
    }
  }
  return true;
}

/* The reader a plant waiting for one more VehicleState reader starts on (--gate-plant). */
static bool create_gate_reader(dds_entity_t participant) {
  const dds_entity_t topic = lgcy_create_topic(participant, LGCY_VEHICLE_STATE);
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t reader = topic < 0 ? topic : dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "cyclone_sub: gate reader of %s: %s\n", lgcy_types[LGCY_VEHICLE_STATE].topic,
            dds_strretcode(reader));
    return false;
  }
  printf("cyclone_sub: plant writers matched\n");
  fflush(stdout);
  return true;
}

int main(int argc, char **argv) {
  const char *out_dir = NULL;
  lgcy_mode mode = LGCY_LOCKSTEP;
  uint32_t domain = lgcy_default_domain();
  bool wait_for_pipeline = false;
  bool gate_plant = false;
  for (int i = 1; i < argc; ++i) {
    const char *arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (strcmp(arg, "--out") == 0 && has_value) {
      out_dir = argv[++i];
    } else if (strcmp(arg, "--mode") == 0 && has_value) {
      if (!lgcy_parse_mode(argv[++i], &mode)) return usage();
    } else if (strcmp(arg, "--domain") == 0 && has_value) {
      if (!lgcy_parse_domain(argv[++i], &domain)) return usage();
    } else if (strcmp(arg, "--wait-for-pipeline") == 0) {
      wait_for_pipeline = true;
    } else if (strcmp(arg, "--gate-plant") == 0) {
      gate_plant = true;
    } else {
      return usage();
    }
  }
  if (out_dir == NULL) return usage();
  if (!make_directories(out_dir)) {
    fprintf(stderr, "cyclone_sub: cannot create %s: %s\n", out_dir, strerror(errno));
    return 1;
  }
  lgcy_install_stop();
  const dds_entity_t participant = lgcy_participant("cyclone_sub", domain);
  if (participant < 0) return 1;

  int status = 0;
  topic_out topics[LGCY_TYPE_COUNT];
  memset(topics, 0, sizeof topics);
  const dds_entity_t waitset = dds_create_waitset(participant);
  for (int type = 0; type < LGCY_TYPE_COUNT; ++type) {
    const lgcy_type *t = &lgcy_types[type];
    const dds_entity_t topic = lgcy_create_topic(participant, type);
    dds_qos_t *qos = lgcy_qos(type, mode, false);
    topics[type].reader = topic < 0 ? topic : dds_create_reader(participant, topic, qos, NULL);
    dds_delete_qos(qos);
    if (topics[type].reader < 0) {
      fprintf(stderr, "cyclone_sub: reader of %s: %s\n", t->topic,
              dds_strretcode(topics[type].reader));
      status = 1;
      goto done;
    }
    const size_t length = strlen(out_dir) + strlen(t->file) + 2;
    char *path = malloc(length);
    snprintf(path, length, "%s/%s", out_dir, t->file);
    topics[type].file = fopen(path, "w");
    if (topics[type].file == NULL) {
      fprintf(stderr, "cyclone_sub: cannot write %s: %s\n", path, strerror(errno));
      free(path);
      status = 1;
      goto done;
    }
    free(path);
    lgcy_write_header(topics[type].file, type);
    const dds_entity_t condition = dds_create_readcondition(topics[type].reader, DDS_ANY_STATE);
    dds_waitset_attach(waitset, condition, (dds_attach_t)type);
  }

  if (wait_for_pipeline) {
    static const int kPipeline[] = {LGCY_ROAD_POSITION, LGCY_ROAD_HORIZON, LGCY_RISK,
                                    LGCY_WARNING};
    const dds_time_t deadline = dds_time() + DDS_SECS(10);
    bool matched = false;
    while (!matched && !lgcy_stop_requested && dds_time() < deadline) {
      matched = true;
      for (size_t i = 0; i < sizeof kPipeline / sizeof kPipeline[0]; ++i) {
        dds_subscription_matched_status_t s;
        dds_get_subscription_matched_status(topics[kPipeline[i]].reader, &s);
        if (s.current_count == 0) matched = false;
      }
      if (!matched) dds_sleepfor(DDS_MSECS(20));
    }
    if (!matched && !lgcy_stop_requested) {
      fprintf(stderr,
              "cyclone_sub: --wait-for-pipeline: not every pipeline topic had a writer after "
              "10 s\n");
      status = 1;
      goto done;
    }
  }
  printf("cyclone_sub: ready (domain %" PRIu32 ", %s)\n", domain,
         mode == LGCY_LOCKSTEP ? "lockstep" : "realtime");
  fflush(stdout);

  dds_time_t next_flush = dds_time() + DDS_MSECS(100);
  while (!lgcy_stop_requested && status == 0) {
    if (gate_plant && plant_writers_matched(topics)) {
      if (!create_gate_reader(participant)) {
        status = 1;
        break;
      }
      gate_plant = false;
    }
    dds_attach_t triggered[LGCY_TYPE_COUNT];
    const dds_return_t n = dds_waitset_wait(waitset, triggered, LGCY_TYPE_COUNT, DDS_MSECS(100));
    if (n < 0) {
      fprintf(stderr, "cyclone_sub: dds_waitset_wait: %s\n", dds_strretcode(n));
      status = 1;
    }
    for (dds_return_t i = 0; i < n && status == 0; ++i) {
      const int type = (int)triggered[i];
      if (!take_all(&topics[type], type)) status = 1;
    }
    if (dds_time() >= next_flush) {
      for (int type = 0; type < LGCY_TYPE_COUNT; ++type) fflush(topics[type].file);
      next_flush = dds_time() + DDS_MSECS(100);
    }
  }
  /* Whatever is still queued when the stop came is written too. */
  for (int type = 0; type < LGCY_TYPE_COUNT && status == 0; ++type) {
    if (!take_all(&topics[type], type)) status = 1;
  }
  for (int type = 0; type < LGCY_TYPE_COUNT; ++type) {
    printf("cyclone_sub: %s: %zu samples, %zu rows\n", lgcy_types[type].topic,
           topics[type].samples, topics[type].rows);
  }

done:
  for (int type = 0; type < LGCY_TYPE_COUNT; ++type) {
    if (topics[type].file != NULL && fclose(topics[type].file) != 0) {
      fprintf(stderr, "cyclone_sub: writing %s: %s\n", lgcy_types[type].file, strerror(errno));
      status = 1;
    }
  }
  dds_delete(participant);
  return status;
}
