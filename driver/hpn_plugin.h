/* hpn's plugin interface: built-ins implemented in a shared library that
 * `hpn solve --plugin lib.so` (and `hpn lint --plugin`) loads. Plain C, so a
 * plugin can be written in C, C++ or anything that exports C symbols; it is
 * installed as <hpn/plugin.h>. docs/extending.md is the guide.
 *
 * A plugin exports one function, hpn_plugin_init, returning a description of
 * its built-ins: a name, a kind, a signature in .hpn syntax and a C function
 * each. hpn checks HPN_PLUGIN_ABI before it touches anything else, so a
 * plugin built against another version of this header is refused with a
 * message, never called.
 *
 * Calls: hpn passes the arguments as hpn_value (valid during the call only)
 * and the plugin answers through the host's functions: one value for a test
 * (a bool), a function (any value) or a suggester (a sequence: begin_seq,
 * the candidates, end_seq); nothing for a primitive that succeeds. To refuse
 * (a primitive the world cannot do) or fail (a call that cannot be answered),
 * call host->fail with a message; hpn reports it in the run's explanation.
 * Results are memoised by hpn per world state, like the stdlib's.
 */
#ifndef HPN_PLUGIN_H
#define HPN_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised whenever a struct below changes its layout or meaning. */
#define HPN_PLUGIN_ABI 1

typedef enum hpn_kind {
  HPN_NOTHING = 0,
  HPN_BOOL = 1,
  HPN_INT = 2,
  HPN_REAL = 3,
  HPN_STRING = 4,
  HPN_ENTITY = 5, /* s: the object's name */
  HPN_REGION = 6, /* s: a named region's name, else NULL (a region a world made) */
  HPN_POSE = 7,
  HPN_PATH = 8,
  HPN_SET = 9, /* elems, count: in hpn's canonical order */
  HPN_SEQ = 10,
  HPN_STATE = 11 /* `start`: the world's state now */
} hpn_kind;

typedef struct hpn_value {
  int32_t kind;  /* an hpn_kind */
  int64_t i;     /* HPN_BOOL (0 or 1), HPN_INT */
  double r;      /* HPN_REAL */
  const char* s; /* HPN_STRING, HPN_ENTITY, a named HPN_REGION; else NULL */
  uint32_t id;   /* hpn's id of this value: put_value(id) answers it back */
  const struct hpn_value* elems;
  size_t count;
} hpn_value;

/* What a plugin's answer is built into; opaque. */
typedef struct hpn_answer hpn_answer;

typedef struct hpn_host {
  uint32_t abi; /* HPN_PLUGIN_ABI of the hpn calling */
  void (*put_bool)(hpn_answer* a, int value);
  void (*put_int)(hpn_answer* a, int64_t value);
  void (*put_real)(hpn_answer* a, double value);
  void (*put_string)(hpn_answer* a, const char* value);
  void (*put_nothing)(hpn_answer* a);
  /* An object of the problem, by name; an unknown name fails the call. */
  void (*put_entity)(hpn_answer* a, const char* name);
  /* A value hpn passed in (any kind, regions and paths included), by its id. */
  void (*put_value)(hpn_answer* a, uint32_t id);
  void (*begin_seq)(hpn_answer* a);
  void (*end_seq)(hpn_answer* a);
  void (*begin_set)(hpn_answer* a);
  void (*end_set)(hpn_answer* a);
  /* The call fails (a primitive: the step is refused) with this message. */
  void (*fail)(hpn_answer* a, const char* message);
} hpn_host;

typedef void (*hpn_builtin_fn)(const hpn_host* host, hpn_answer* answer, const hpn_value* args, size_t nargs,
                               void* user);

typedef struct hpn_builtin_def {
  const char* name;      /* as the domain calls it */
  const char* kind;      /* "test", "function", "suggester" or "primitive" */
  const char* signature; /* "(a: City, b: City): real"; a primitive has no ": RESULT" */
  hpn_builtin_fn fn;
  void* user; /* passed back on every call */
} hpn_builtin_def;

typedef struct hpn_plugin {
  uint32_t abi;     /* HPN_PLUGIN_ABI */
  const char* name; /* for messages */
  size_t count;
  const hpn_builtin_def* builtins;
} hpn_plugin;

/* The symbol every plugin exports. */
typedef const hpn_plugin* (*hpn_plugin_init_fn)(void);
#define HPN_PLUGIN_INIT_SYMBOL "hpn_plugin_init"

#ifdef __cplusplus
}
#endif

#endif /* HPN_PLUGIN_H */
