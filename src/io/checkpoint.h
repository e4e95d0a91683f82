/* Checkpoint files: everything a run needs to continue from an output row.
 *
 * The file is text up to the solver snapshot, so that a person can read what it holds:
 *
 *     gelview-checkpoint 2
 *     length 0000000000012345          whole file, bytes (fixed width)
 *     row 20                           output row index k (row 0 is t = 0)
 *     time 0.20000000000000001         its time, %.17g
 *     csv_rows 21                      data rows in the CSV at that point (-1: no CSV file)
 *     csv_bytes 2345                   the CSV's length in bytes, header included (-1: none)
 *     csv_crc32 1a2b3c4d               CRC-32 of those bytes
 *     snapshot_doubles 1234
 *     snapshot_format binary64-le      (or -be: the machine's byte order)
 *     snapshot_method esdirk32         the integrator whose state the snapshot holds
 *     config_bytes 3456
 *     end-of-header
 *     <the full configuration: a preset as preset_write() writes it, config_bytes long>
 *     <the solver snapshot (gel_sim_snapshot_save): snapshot_doubles raw doubles>
 *     crc32 0a1b2c3d                   CRC-32 (zlib) of every byte before this line
 *
 * Writing goes to a unique PATH.tmp-XXXXXX, fsync, rename to PATH (only if PATH is a regular
 * file or absent), fsync of the directory: a crash leaves either the old checkpoint or the
 * new one (and at most a stray temporary). Reading checks, in order: the magic line, the
 * version, the length (truncated or longer files), the checksum, then the fields.
 *
 * Version 1 had no snapshot_method line; such a file is still read, its snapshot taken as
 * the configured solver.method's (the only method that version could have written it with).
 * A version 2 snapshot of another method than its configuration's, or of a method this
 * gelview does not have, is refused: its values would be read as another layout. */
#ifndef CHECKPOINT_H
#define CHECKPOINT_H

#include <stddef.h>

#include "gel_config.h"
#include "io_error.h"

enum { CHECKPOINT_VERSION = 2, CHECKPOINT_VERSION_UNTAGGED = 1 };

typedef struct {
    long row;
    double t;
    long csv_rows;         /* -1: the run wrote no CSV file (none, or standard output) */
    long long csv_bytes;   /* -1 with csv_rows */
    unsigned long csv_crc;
    gel_config cfg;
    size_t n_snap;
    double *snap;          /* n_snap values; owned (checkpoint_free) after checkpoint_read */
} checkpoint;

/* Writes c atomically to path. IO_EFAIL with "cannot write PATH: reason" on failure. */
io_status checkpoint_write(const char *path, const checkpoint *c, io_error *err);
/* The same, keeping the new file flock'ed in *lock_fd (-1 at first; the previous file's lock
 * is closed), so that a second run checkpointing to path is refused, naming this one. */
io_status checkpoint_write_locked(const char *path, const checkpoint *c, int *lock_fd,
                                  io_error *err);

/* Reads and verifies path into c. On failure (IO_EINPUT: not a usable checkpoint; IO_EFAIL:
 * out of memory) err->msg is one line without the path ("not a gelview checkpoint",
 * "truncated: 100 of 5000 bytes", "checksum mismatch", ...) and c holds nothing to free. */
io_status checkpoint_read(const char *path, checkpoint *c, io_error *err);
void checkpoint_free(checkpoint *c);

/* The same checks on a checkpoint's bytes in memory (what checkpoint_read does after reading
 * the file; the fuzzer's entry point). */
io_status checkpoint_parse(const char *buf, size_t len, checkpoint *c, io_error *err);

/* CRC-32 (zlib's) of n bytes continuing crc (start with 0). */
unsigned long checkpoint_crc32(unsigned long crc, const void *buf, size_t n);

/* The first parameter-table key whose value differs between a and b (NaN equals NaN), or
 * NULL if none does. run.t_end and the render.* keys are not compared: a resumed run may end
 * elsewhere, and frames do not change the solution. */
const char *checkpoint_config_diff(const gel_config *a, const gel_config *b);

#endif
