/* VTK XML output for ParaView: `gelview --headless PRESET --vtk DIR`.
 *
 * One RectilinearGrid file per output time, DIR/gel_00000.vtr, DIR/gel_00001.vtr, ..., and
 * a collection DIR/gel.pvd that lists every file with its time. Every file is written to a
 * temporary name and renamed into place, and gel.pvd is rewritten after every new file, so
 * that a run that stops or is killed leaves a valid series of the files so far.
 *
 * The grid (VTK's x, y, z = the model's x, -, z; units of H):
 *   2D: the nx points x_i = i * Lambda / nx of the periodic [0, Lambda) (the point at Lambda,
 *       a copy of x = 0, is not repeated) times the n cell centres of the column grid
 *       (gel cells, then supernatant cells up to the lid): dimensions nx x 1 x n.
 *   1D: the column as a 1-cell-wide grid: x = 0 and 1 (the same values on both) times the
 *       cell centres: dimensions 2 x 1 x n.
 * Point data, Float64, base64-encoded binary (format="binary", UInt32 byte-count header,
 * little or big endian as the machine is):
 *   one array per species of the chemistry (species.h), named by it: a mobile species
 *   (c, a: free copper and acid) in every cell, a bound one (b, beta) in the gel cells, NaN above
 *   p                 pore pressure: gel cells, NaN above
 *   u_x, u_z          the gel's displacement, interpolated linearly from the gel's faces
 *                     to its cell centres: gel cells, NaN above (1D: u_x = 0 in the gel)
 *   velocity          2D only: the lab-frame fluid velocity (vx, 0, vz), every cell (q in
 *                     the gel, V above). The 1D column has no velocity field: not written.
 * Field data TimeValue holds the output time, as the .pvd does. */
#ifndef VTK_H
#define VTK_H

#include "io_error.h"
#include "sim.h"

typedef struct vtk_series vtk_series;

/* Creates DIR if it does not exist (IO_EINPUT if it cannot be, or is not a directory;
 * failures while writing are IO_EFAIL). keep_until < 0: a new series (an old gel.pvd in DIR is
 * replaced with the first file). keep_until >= 0 (a resumed run): the entries of an existing
 * DIR/gel.pvd up to that time are kept and new files are numbered after them. */
io_status vtk_series_open(const char *dir, double keep_until, vtk_series **out, io_error *err);
void vtk_series_free(vtk_series **v);

/* Field data "provenance" (a String array) in every later file: the run's record
 * (provenance.h). text must outlive the series. */
void vtk_series_set_provenance(vtk_series *v, const char *text);

/* Writes the state of s at its current output time as the next file, then rewrites gel.pvd. */
io_status vtk_series_write(vtk_series *v, const gel_sim *s, io_error *err);

#endif
