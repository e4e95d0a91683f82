/* VTK XML output for ParaView: `gelview --headless PRESET --vtk DIR`.
 *
 * Per output time n a multiblock DIR/gel_NNNNN.vtm of two pieces, DIR/gel_NNNNN_gel.vts and
 * DIR/gel_NNNNN_supernatant.vts, and a collection DIR/gel.pvd listing every .vtm with its time.
 * Every file is written to a temporary name and renamed into place (the pieces, then the
 * .vtm, then gel.pvd, rewritten after every output), so that a run that stops or is killed
 * leaves a valid series of the outputs so far.
 *
 * Both pieces are StructuredGrids in deformed coordinates spanning x in [0, Lambda] with
 * nx + 1 point columns: the last repeats x = 0 at x = Lambda, closing the periodic seam (1D:
 * the column at x = 0 and 1, a strip one unit wide). Units of H for lengths, tau for time,
 * U0 = H/tau for velocities; every array carries its unit as VTK's UNITS_LABEL information
 * key (the species' from species.h, p pbar, u and Points H, velocity U0, TimeValue tau).
 *   gel (StructuredGrid, "gel"): rows at the substrate z = 0, the n_gel cell centres and the
 *     surface z = 1, each point at its deformed position (x + u_x, 0, z + u_z): the top row
 *     is the surface h(x, t) = 1 + u_z(x, 1). Arrays: one per species of the chemistry
 *     (species.h: c, a, b, beta), p, u = (u_x, 0, u_z) (exact at z = 0 and 1, interpolated
 *     linearly from the faces to the centres; the points already include it, so Warp By
 *     Vector with u and a scale factor s - 1 shows it s times), and in 2D velocity = (v_x, 0,
 *     v_z), the lab-frame flux q. At the boundary rows the species and p are the adjacent
 *     cell's, except c and a at the surface (their interface value, linear between the cell
 *     centres either side), and the velocity is (v_x of the bottom cell, 0, 0) at the
 *     impermeable substrate and the interface velocity V = q at the surface.
 *   supernatant (StructuredGrid, "supernatant"): rows at the gel's deformed surface (the
 *     gel's top row, point for point), the supernatant's cell centres and the lid
 *     z = 1 + alpha, the surface's displacement fading linearly to none at the lid, so that
 *     the two blocks tile the whole cell with neither gap nor overlap; arrays: the mobile
 *     species (c, a; the interface's at the surface, the top cell's at the lid) and in 2D
 *     velocity (V; the interface's at the surface, 0 at the no-slip lid).
 * The 1D column has no flow: no velocity array. Data are Float32, zlib-compressed appended
 * raw binary (compressor="vtkZLibDataCompressor", one block per array); field data
 * TimeValue (Float64) holds the output time, as the .pvd does. */
#ifndef VTK_H
#define VTK_H

#include "gel_fields.h"
#include "io_error.h"

typedef struct vtk_series vtk_series;

/* Creates DIR if it does not exist (IO_EINPUT if it cannot be, or is not a directory;
 * failures while writing are IO_EFAIL). keep_until < 0: a new series (an old gel.pvd in DIR is
 * replaced with the first output). keep_until >= 0 (a resumed run): the entries of an existing
 * DIR/gel.pvd up to that time are kept and new outputs are numbered after them. */
io_status vtk_series_open(const char *dir, double keep_until, vtk_series **out, io_error *err);
void vtk_series_free(vtk_series **v);

/* Field data "provenance" (a String array) in every later file: the run's record
 * (provenance.h). text must outlive the series. */
void vtk_series_set_provenance(vtk_series *v, const char *text);

/* Writes the snapshot f (at its time f->t) as the next output, then rewrites gel.pvd. */
io_status vtk_series_write(vtk_series *v, const gel_fields *f, io_error *err);

#endif
