/* tap_wire: a delayed Ethernet link for the network-namespace tests, for kernels without the
 * netem qdisc (and without NFQUEUE). It creates two TAP devices and carries every frame from
 * one to the other, each way, after --delay-ms D plus a uniform --jitter-ms J either way
 * (never below zero; with jitter, frames may arrive out of order, as through netem).
 *   tap_wire --tap NAME_A --tap NAME_B --delay-ms D [--jitter-ms J] [--seed S]
 * Prints "tap_wire: ready" once both devices exist; the caller then moves them into their
 * namespaces (ip link set NAME netns NS: the open devices follow) and gives them addresses.
 * Runs until SIGINT/SIGTERM, prints how many frames it carried, and removes the devices.
 * Exit: 0 stopped by a signal, 1 device error, 2 bad arguments. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

enum { kMaxHeld = 16384, kMaxFrame = 2048 };

typedef struct {
  int64_t release_ns;
  uint64_t order; /* ties leave in arrival order */
  int to;         /* 0 or 1: the device the frame is written to */
  uint16_t length;
  unsigned char frame[kMaxFrame];
} held_frame;

/* A binary min-heap of indices into the frame pool, on (release_ns, order). */
static held_frame pool[kMaxHeld];
static int free_slots[kMaxHeld];
static int free_count = 0;
static int heap[kMaxHeld];
static int heap_size = 0;

static bool before(int a, int b) {
  return pool[a].release_ns < pool[b].release_ns ||
         (pool[a].release_ns == pool[b].release_ns && pool[a].order < pool[b].order);
}

static void heap_push(int slot) {
  int i = heap_size++;
  while (i > 0) {
    const int parent = (i - 1) / 2;
    if (!before(slot, heap[parent])) break;
    heap[i] = heap[parent];
    i = parent;
  }
  heap[i] = slot;
}

static int heap_pop(void) {
  const int top = heap[0];
  const int last = heap[--heap_size];
  int i = 0;
  for (;;) {
    int child = 2 * i + 1;
    if (child >= heap_size) break;
    if (child + 1 < heap_size && before(heap[child + 1], heap[child])) ++child;
    if (!before(heap[child], last)) break;
    heap[i] = heap[child];
    i = child;
  }
  if (heap_size > 0) heap[i] = last;
  return top;
}

static volatile sig_atomic_t stop_requested = 0;
static void on_signal(int signal_number) {
  (void)signal_number;
  stop_requested = 1;
}

static int64_t monotonic_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

/* xorshift64*: uniform in [0, 1). */
static double uniform(uint64_t* state) {
  *state ^= *state >> 12;
  *state ^= *state << 25;
  *state ^= *state >> 27;
  return (double)((*state * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

static int open_tap(const char* name) {
  const int fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK);
  if (fd < 0) {
    fprintf(stderr, "tap_wire: /dev/net/tun: %s\n", strerror(errno));
    return -1;
  }
  struct ifreq request;
  memset(&request, 0, sizeof request);
  request.ifr_flags = IFF_TAP | IFF_NO_PI;
  strncpy(request.ifr_name, name, IFNAMSIZ - 1);
  if (ioctl(fd, TUNSETIFF, &request) < 0) {
    fprintf(stderr, "tap_wire: creating TAP device %s: %s\n", name, strerror(errno));
    close(fd);
    return -1;
  }
  return fd;
}

static bool parse_number(const char* text, double low, double high, double* value) {
  char* end = NULL;
  errno = 0;
  const double v = strtod(text, &end);
  if (errno != 0 || end == text || *end != '\0' || !(v >= low && v <= high)) return false;
  *value = v;
  return true;
}

static int usage(const char* why) {
  fprintf(stderr,
          "tap_wire: %s\nusage: tap_wire --tap NAME_A --tap NAME_B --delay-ms D [--jitter-ms J] "
          "[--seed S]\n",
          why);
  return 2;
}

int main(int argc, char** argv) {
  const char* names[2] = {NULL, NULL};
  double delay_ms = -1, jitter_ms = 0, seed = 1;
  for (int i = 1; i < argc; ++i) {
    if (i + 1 >= argc) return usage("every flag takes a value");
    const char* flag = argv[i];
    const char* value = argv[++i];
    bool ok = true;
    if (strcmp(flag, "--tap") == 0) {
      ok = strlen(value) > 0 && strlen(value) < IFNAMSIZ && (names[0] == NULL || names[1] == NULL);
      names[names[0] == NULL ? 0 : 1] = value;
    } else if (strcmp(flag, "--delay-ms") == 0) {
      ok = parse_number(value, 0, 10000, &delay_ms);
    } else if (strcmp(flag, "--jitter-ms") == 0) {
      ok = parse_number(value, 0, 10000, &jitter_ms);
    } else if (strcmp(flag, "--seed") == 0) {
      ok = parse_number(value, 1, 1e15, &seed);
    } else {
      return usage("unknown flag");
    }
    if (!ok) {
      fprintf(stderr, "tap_wire: %s: '%s' is out of range\n", flag, value);
      return 2;
    }
  }
  if (names[0] == NULL || names[1] == NULL || delay_ms < 0)
    return usage("two --tap and --delay-ms are required");
  const int64_t delay_ns = (int64_t)(delay_ms * 1e6), jitter_ns = (int64_t)(jitter_ms * 1e6);
  uint64_t rng = (uint64_t)seed;

  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_signal;
  sigaction(SIGINT, &action, NULL);
  sigaction(SIGTERM, &action, NULL);

  const int fds[2] = {open_tap(names[0]), open_tap(names[1])};
  if (fds[0] < 0 || fds[1] < 0) return 1;
  for (int i = 0; i < kMaxHeld; ++i) free_slots[free_count++] = kMaxHeld - 1 - i;
  printf("tap_wire: ready (%s <-> %s, delay %g ms, jitter %g ms)\n", names[0], names[1], delay_ms,
         jitter_ms);
  fflush(stdout);

  uint64_t carried = 0, overflowed = 0, order = 0;
  int status = 0;
  while (!stop_requested) {
    int timeout_ms = -1; /* nothing held: until a frame or a signal */
    if (heap_size > 0) {
      const int64_t wait_ns = pool[heap[0]].release_ns - monotonic_ns();
      timeout_ms = wait_ns <= 0 ? 0 : (int)((wait_ns + 999999) / 1000000);
    }
    struct pollfd polled[2] = {{fds[0], POLLIN, 0}, {fds[1], POLLIN, 0}};
    const int ready = poll(polled, 2, timeout_ms);
    if (ready < 0 && errno != EINTR) {
      fprintf(stderr, "tap_wire: poll: %s\n", strerror(errno));
      status = 1;
      break;
    }
    for (int from = 0; from < 2 && ready > 0; ++from) {
      if (!(polled[from].revents & POLLIN)) continue;
      for (;;) { /* everything the device has now */
        static unsigned char frame[65536];
        const ssize_t n = read(fds[from], frame, sizeof frame);
        if (n <= 0) break;
        if (free_count == 0 || n > kMaxFrame) {
          ++overflowed; /* a full wire, or a frame larger than the MTU allows: dropped */
          continue;
        }
        int64_t wait_ns = delay_ns;
        if (jitter_ns > 0) wait_ns += (int64_t)((2.0 * uniform(&rng) - 1.0) * (double)jitter_ns);
        if (wait_ns < 0) wait_ns = 0;
        const int slot = free_slots[--free_count];
        pool[slot].release_ns = monotonic_ns() + wait_ns;
        pool[slot].order = order++;
        pool[slot].to = 1 - from;
        pool[slot].length = (uint16_t)n;
        memcpy(pool[slot].frame, frame, (size_t)n);
        heap_push(slot);
      }
    }
    const int64_t now = monotonic_ns();
    while (heap_size > 0 && pool[heap[0]].release_ns <= now) {
      const int slot = heap_pop();
      if (write(fds[pool[slot].to], pool[slot].frame, pool[slot].length) == pool[slot].length)
        ++carried;
      free_slots[free_count++] = slot;
    }
  }
  printf("tap_wire: %llu frames carried, %llu dropped (wire full or oversized)\n",
         (unsigned long long)carried, (unsigned long long)overflowed);
  close(fds[0]);
  close(fds[1]);
  return status;
}
