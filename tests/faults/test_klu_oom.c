/* KLU's out-of-memory (status -2) is reported as out of memory (GEL_ENOMEM), not as a
 * singular matrix (issue 13, item 4): an allocator that fails once installed in
 * SuiteSparse_config (KLU allocates through it) for one call of sp_solver_init or
 * sp_solver_factor, then restored; a singular matrix still says singular, and with the
 * allocator back the same solver factors and solves. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <suitesparse/SuiteSparse_config.h>

#include "sparse.h"

enum { N = 40 };

static int failures;

static void check(int ok, const char *what, const gel_error *e)
{
    if (!ok) {
        printf("FAIL: %s (%s: %s)\n", what, gel_status_name(e->code), e->msg);
        failures++;
    }
}

static void *no_malloc(size_t n)
{
    (void)n;
    return NULL;
}

static void *no_calloc(size_t n, size_t m)
{
    (void)n, (void)m;
    return NULL;
}

static struct SuiteSparse_config_struct saved;

static void fail_allocations(void)
{
    saved = SuiteSparse_config;
    SuiteSparse_config.malloc_func = no_malloc;
    SuiteSparse_config.calloc_func = no_calloc;
}

static void restore_allocations(void)
{
    SuiteSparse_config = saved;
}

/* A tridiagonal pattern: the diagonal is added by sp_pattern_build. */
static void tridiagonal(sp_pattern *p)
{
    int rows[2 * N], cols[2 * N], k = 0;
    for (int i = 0; i + 1 < N; i++) {
        rows[k] = i, cols[k++] = i + 1;
        rows[k] = i + 1, cols[k++] = i;
    }
    gel_error e;
    if (sp_pattern_build(p, N, k, rows, cols, &e) != GEL_OK) {
        printf("FAIL: pattern: %s\n", e.msg);
        exit(1);
    }
}

static void fill(sp_solver *s, double diag)
{
    for (int k = 0; k < s->pat->nnz; k++)
        s->Ax[k] = -1;
    for (int i = 0; i < N; i++)
        s->Ax[s->pat->diag[i]] = diag;
}

static int is_oom(gel_status st, const gel_error *e)
{
    return st == GEL_ENOMEM && strstr(e->msg, "out of memory") && !strstr(e->msg, "singular");
}

int main(void)
{
    sp_pattern p;
    tridiagonal(&p);
    sp_solver s;
    gel_error e = { 0 };
    int full;

    fail_allocations();  /* klu_analyze cannot allocate */
    gel_status st = sp_solver_init(&s, &p, &e);
    restore_allocations();
    check(is_oom(st, &e), "klu_analyze without memory is out of memory", &e);
    sp_solver_free(&s);

    st = sp_solver_init(&s, &p, &e);
    check(st == GEL_OK, "init", &e);
    memset(s.Ax, 0, sizeof(double) * (size_t)p.nnz);  /* the zero matrix */
    st = sp_solver_factor(&s, &full, &e);
    check(st == GEL_ESOLVE && strstr(e.msg, "singular"), "a zero matrix is singular", &e);

    fill(&s, 4);
    fail_allocations();  /* klu_factor cannot allocate */
    st = sp_solver_factor(&s, &full, &e);
    restore_allocations();
    check(is_oom(st, &e), "klu_factor without memory is out of memory", &e);

    st = sp_solver_factor(&s, &full, &e);  /* memory back: the same solver recovers */
    check(st == GEL_OK && full == 1, "factor after the allocator is restored", &e);
    double x[N];
    for (int i = 0; i < N; i++)
        x[i] = 1;
    st = sp_solver_solve(&s, x, &e);
    /* row 0 of M x = 1 with M = tridiag(-1, 4, -1): a real solution came back */
    check(st == GEL_OK && fabs(4 * x[0] - x[1] - 1) < 1e-12, "solve", &e);
    sp_solver_free(&s);
    sp_pattern_free(&p);
    if (failures == 0)
        printf("klu_oom: all checks passed\n");
    return failures != 0;
}
