#include "suggest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { WORD_MAX = 64 }; /* longer words are compared on their first WORD_MAX characters */

static int min3(int a, int b, int c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }

int suggest_distance(const char *a, const char *b)
{
    int n = (int)strnlen(a, WORD_MAX), m = (int)strnlen(b, WORD_MAX);
    int d[WORD_MAX + 1][WORD_MAX + 1];
    for (int i = 0; i <= n; i++)
        d[i][0] = i;
    for (int j = 0; j <= m; j++)
        d[0][j] = j;
    for (int i = 1; i <= n; i++)
        for (int j = 1; j <= m; j++) {
            int cost = a[i - 1] != b[j - 1];
            d[i][j] = min3(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost);
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < d[i][j])
                d[i][j] = d[i - 2][j - 2] + 1;  /* two neighbours swapped */
        }
    return d[n][m];
}

int suggest_nearest(const char *word, const char *(*next)(void *ctx, size_t i), void *ctx,
                    char *out, size_t size)
{
    int len = (int)strlen(word), limit = len / 3;
    limit = limit < 1 ? 1 : limit > 3 ? 3 : limit;
    const char *c;
    int best_d = limit + 1;
    for (size_t i = 0; (c = next(ctx, i)) != NULL; i++) {
        int dist = suggest_distance(word, c);
        if (dist < best_d && strcmp(word, c) != 0) {
            best_d = dist;
            snprintf(out, size, "%s", c);
        }
    }
    return best_d <= limit;
}

void suggest_hint(const char *word, const char *(*next)(void *ctx, size_t i), void *ctx,
                  char *buf, size_t size)
{
    char best[WORD_MAX + 1];
    if (suggest_nearest(word, next, ctx, best, sizeof best))
        snprintf(buf, size, " (did you mean '%s'?)", best);
    else if (size)
        buf[0] = '\0';
}
