/* "Did you mean": the candidate nearest a mistyped word by edit distance (insertions,
 * deletions, substitutions and swaps of neighbours each count one), when it is near enough
 * to be the likely intent. */
#ifndef SUGGEST_H
#define SUGGEST_H

#include <stddef.h>

/* Edit distance between a and b (the optimal string alignment distance). */
int suggest_distance(const char *a, const char *b);

/* The candidate nearest word into out (1), or 0 if none is within a third of the word's
 * length (at least 1, at most 3 edits). next(ctx, i) gives candidate i (valid until the next
 * call), NULL past the last. */
int suggest_nearest(const char *word, const char *(*next)(void *ctx, size_t i), void *ctx,
                    char *out, size_t size);

/* " (did you mean 'X'?)" into buf for the nearest candidate, or "" for none. */
void suggest_hint(const char *word, const char *(*next)(void *ctx, size_t i), void *ctx,
                  char *buf, size_t size);

#endif
