/* Sparse matrices with a fixed pattern, and their direct solution with KLU.
 *
 * A Jacobian is assembled as a stream of (row, col, value) contributions in a fixed order.
 * The pattern is built once from that stream; afterwards each contribution k is added into
 * value slot[k] (duplicates accumulate), so assembly needs no search. KLU analyses the
 * pattern once; numeric factors are recomputed only when the caller asks for it, reusing
 * the pivot order (klu_refactor) when the values change smoothly. */
#ifndef SPARSE_H
#define SPARSE_H

#include <suitesparse/klu.h>

#include "gel_error.h"

typedef struct {
    int n, nnz, n_emit;
    int *Ap, *Ai;  /* compressed sparse column pattern, rows sorted */
    int *slot;     /* contribution k -> index into the value array */
    int *diag;     /* index of (i, i), always present */
} sp_pattern;

/* rows[k], cols[k] for k < n_emit; the diagonal is added if missing. */
gel_status sp_pattern_build(sp_pattern *p, int n, int n_emit, const int *rows, const int *cols,
                            gel_error *err);
void sp_pattern_free(sp_pattern *p);

/* LU factors on the pivot order of KLU's last full factorization, in flat arrays of the
 * permuted indices: its refactorizations and solves as plain loops (KLU's generic ones cost
 * about 20 instructions a flop on the column's nearly tridiagonal blocks). Block k of KLU's
 * block triangular form is the permuted indices R[k] .. R[k + 1]. */
typedef struct {
    int n, nblocks, nv;
    int *R, *P, *Q;           /* permuted k is original row P[k], original column Q[k] */
    int *Lp, *Li, *Up, *Ui;   /* strictly lower and upper factors by column, rows ascending */
    int nA, *Asrc, *Apos;     /* A's entries in the diagonal blocks: Ax index, place in V */
    int nZ, *Zpos;            /* the places of the fill, which A does not set */
    int *Fp, *Fsrc, *Fi;      /* those above the blocks (KLU's F) by permuted column */
    /* column j's updates V[dst] -= V[l] V[u] before its pivot, Op[j] .. Op[j + 1] */
    int *Op, *Odst, *Ol, *Ou;
    double *V;                /* U's values by column, the diagonal, L's, then F's (Fx) */
    double *dinv, *Fx;
    /* The solve by rows, block by block from the last. The column's factors are nearly
     * bidiagonal, so a solve is one long chain of rows each waiting for the one before:
     * that entry (L's (k, k - 1) forward, U's (k, k + 1) backward) is kept apart, Gnb and
     * Hnb (0 where absent), and multiplies the row before's value in a register. Forward,
     * row k's other F and L entries Gp[k] .. Gp[k + 1]; backward, its other U entries
     * Hp[k] .. Hp[k + 1], those and Hnb divided by the pivot. An entry's column is its
     * place in X, its value made from V[src] at each refactorization (-1: none). */
    int inplace;              /* P == Q: X is b itself, indexed by the original rows */
    int *Xi;                  /* permuted row k's place in X */
    int *Gp, *Gcol, *Gsrc, *Hp, *Hcol, *Hsrc, *Gnb_src, *Hnb_src;
    double *Gx, *Hx, *Gnb, *Hnb;
    double *W;                /* the solve's work when not in place (two right-hand sides) */
} sp_lu;

typedef struct {
    const sp_pattern *pat;
    klu_common common;
    klu_symbolic *symbolic;
    klu_numeric *numeric;
    double *Ax;   /* values of the matrix to factor, in the pattern's order */
    int flat;     /* set by the caller before the first factorization: use sp_lu */
    sp_lu lu;     /* n = 0 until built */
} sp_solver;

gel_status sp_solver_init(sp_solver *s, const sp_pattern *pat, gel_error *err);
/* Factors the current Ax. *full is set to 1 when a full factorization (new pivots) was
 * needed, 0 when the old pivot order was reused. */
gel_status sp_solver_factor(sp_solver *s, int *full, gel_error *err);
/* Solves M x = b in place. */
gel_status sp_solver_solve(sp_solver *s, double *b, gel_error *err);
/* Where assembly routines send their entries: one routine serves the pattern (rows and
 * cols recorded), the values (vals written) and a count (neither), so pattern and values
 * can never disagree. */
typedef struct {
    int k;
    int *rows, *cols;
    double *vals;
    int *marks;   /* where not NULL, sp_mark records the next emission's index here */
    int n_marks;
} sp_sink;

/* Marks the next emission (the finite column's entries of A in J = (I + A) J0). */
static inline void sp_mark(sp_sink *sk)
{
    if (sk->marks)
        sk->marks[sk->n_marks] = sk->k;
    sk->n_marks++;
}

/* Inline: the finite-strain column emits every entry at every Jacobian. */
static inline void sp_emit(sp_sink *sk, int row, int col, double v)
{
    if (sk->rows) {
        sk->rows[sk->k] = row;
        sk->cols[sk->k] = col;
    } else if (sk->vals) {
        sk->vals[sk->k] = v;
    }
    sk->k++; /* with neither, the sink only counts */
}
/* The four entries of an exchange T (y_r - y_l) between unknowns l and r of cells of widths
 * wl and wr: a conservative finite-volume flux. */
void sp_emit_exchange(sp_sink *sk, int l, int r, double T, double wl, double wr);

/* The same for nrhs right-hand sides stored one after the other. */
gel_status sp_solver_solve_many(sp_solver *s, double *b, int nrhs, gel_error *err);
void sp_solver_free(sp_solver *s);

#endif
