#!/usr/bin/env python3
"""The slab decomposition's cost at many processes (docs/scaling.md): for a flume of length L, mean depth d
and spacing dx, at each process count the owned and halo particles per process, the messages and bytes
each sends per step, and the parallel efficiency this implies with the measured per-core speed, network
latency and bandwidth. Prints a Markdown table.

The model (the measured figures of docs/parallel.md feed it):
- owned particles per process n = N / P, N = L d / dx^2 (fluid; the walls add a few rows);
- the halo is halo_supports kernel supports of 2h plus dx wide on each inner side: w = (2 halo_supports
  h_over_dx + 1) dx, holding w d / dx^2 particles a side;
- every halo copy's rates are computed too (the integrator steps owned and halo alike): the work is
  n + 2 halo, of which n is useful;
- each step has four exchanges to each neighbour: the migration and the halo rebuild, each a count and a
  data message, and two refreshes (within the step and at its end), one data message each, sized by the
  rebuild: 6 messages a neighbour, 12 a step for an inner process; the bytes are about 136 a halo particle
  a side (measured: 147 kB a step for 1,080 halo particles), of which the refresh within the step carries
  40 (x, z, u, w, rho);
- the refresh within the step travels while the owned interior's pairs are evaluated (about half a step's
  compute): its latency and bytes are hidden up to that time (--no-overlap: waited for);
- efficiency = n / R / ((n + 2 halo) / R + 12 latency + bytes / bandwidth - hidden), R the particle-steps/s
  of one core.
"""
import argparse


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--length", type=float, default=22.5, help="flume length L [m]")
    ap.add_argument("--depth", type=float, default=0.44, help="mean water depth d [m] (the 1:20 preset: 0.44)")
    ap.add_argument("--dx", type=float, default=0.005, help="particle spacing [m]")
    ap.add_argument("--h-over-dx", type=float, default=1.75)
    ap.add_argument("--halo-supports", type=float, default=3.0)
    ap.add_argument("--rate", type=float, default=1.9e6, help="particle-steps/s of one core (measured: 1.9e6)")
    ap.add_argument("--latency", type=float, default=2e-6, help="per message [s] (InfiniBand ~2e-6, Ethernet ~5e-5)")
    ap.add_argument("--bandwidth", type=float, default=1e10, help="[bytes/s]")
    ap.add_argument("--bytes-per-halo-particle", type=float, default=136.0)
    ap.add_argument("--ranks", default="1,2,4,16,64,128,256,1024")
    ap.add_argument("--no-overlap", action="store_true", help="the refresh within the step waited for, not overlapped")
    o = ap.parse_args()
    N = o.length * o.depth / o.dx**2
    w = (2 * o.halo_supports * o.h_over_dx + 1) * o.dx
    halo_side = w * o.depth / o.dx**2
    print(f"L = {o.length} m, d = {o.depth} m, dx = {o.dx} m: N = {N:,.0f} particles; halo {w:.4f} m "
          f"({w / o.dx:.1f} dx), {halo_side:,.0f} particles a side; latency {o.latency:g} s, bandwidth {o.bandwidth:g} B/s\n")
    print("| processes | slab width [dx] | owned per process | halo per process | halo / owned | messages a step | "
          "bytes a step | compute [ms a step] | exchange not hidden [ms a step] | efficiency |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for P in (int(p) for p in o.ranks.split(",")):
        n = N / P
        width = o.length / P
        sides = 0 if P == 1 else 1 if P == 2 else 2  # an interior process has two neighbours
        if P > 1 and width < w:
            print(f"| {P} | {width / o.dx:.1f} | | | | | | | | slab narrower than the halo: refused |")
            continue
        halo = sides * halo_side
        msgs = 6 * sides
        bytes_ = halo * o.bytes_per_halo_particle
        compute = (n + halo) / o.rate
        exchange = msgs * o.latency + bytes_ / o.bandwidth
        refresh = sides * o.latency + halo * 40.0 / o.bandwidth  # the refresh within the step
        hidden = 0.0 if o.no_overlap else min(refresh, 0.5 * compute)
        exchange -= hidden
        eff = (n / o.rate) / (compute + exchange)
        print(f"| {P} | {width / o.dx:,.0f} | {n:,.0f} | {halo:,.0f} | {halo / n:.3f} | {msgs} | {bytes_ / 1e3:,.0f} kB | "
              f"{1e3 * compute:.2f} | {1e3 * exchange:.3f} | {eff:.2f} |")


if __name__ == "__main__":
    main()
