"""Which damper current is enough for which bump height?

A designer's question on the default robot (180 kg hull, 13 kg arm, 0.6 m/s, MR dampers at
both joints): for each height of the step the robot drives over, how much coil current do the
two MR dampers need before more current stops paying? "Enough" here is the smallest swept
current whose rms |dC| (the gripper's deviation) is within --tolerance (default 5 %) of the
best rms |dC| any swept current gives at that height.

The same script runs on this machine's cores or on a Dask cluster; only the client changes:

    python current_for_bump.py                           # the core's thread pool, all cores
    python current_for_bump.py --local-cluster 4         # a Dask LocalCluster, 4 processes
    python current_for_bump.py --scheduler tcp://host:8786   # a running Dask cluster

Every Dask worker needs mrarm installed (`pip install ./python` on each, or in the image).
It prints a table, writes current_for_bump.csv, and with matplotlib installed a heatmap
current_for_bump.png.
"""

import argparse
import csv

import numpy as np

import mrarm


def make_client(args):
    """None (the core's thread pool) or a dask.distributed.Client. For a Slurm cluster use
    dask_jobqueue.SLURMCluster(...) and for Kubernetes dask_kubernetes.operator.KubeCluster(...)
    in place of LocalCluster; the rest of the script stays as it is."""
    if args.scheduler:
        from distributed import Client

        return Client(args.scheduler)
    if args.local_cluster:
        from distributed import Client, LocalCluster

        cluster = LocalCluster(n_workers=args.local_cluster, threads_per_worker=1, processes=True)
        return Client(cluster)
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="default", help="preset name or TOML file")
    p.add_argument("--heights", type=int, default=11, help="bump heights from 1 to 6 cm")
    p.add_argument("--currents", type=int, default=11, help="currents from 0 to 2 A")
    p.add_argument("--tolerance", type=float, default=0.05, help="'enough': within this of the best")
    p.add_argument("--scheduler", help="address of a running Dask scheduler")
    p.add_argument("--local-cluster", type=int, metavar="N", help="start a Dask LocalCluster of N workers")
    p.add_argument("--out", default="current_for_bump", help="file stem of the CSV and PNG")
    args = p.parse_args()

    heights = np.linspace(0.01, 0.06, args.heights)
    currents = np.linspace(0.0, 2.0, args.currents)
    grid = {
        "terrain.height": heights,
        # one linked axis: both dampers get the same current
        ("control.current1", "control.current2"): [(i, i) for i in currents],
    }
    client = make_client(args)
    where = "the core's thread pool" if client is None else f"Dask at {client.scheduler.address}"
    print(f"{len(heights) * len(currents)} runs of {args.scenario} on {where}")
    rows = mrarm.sweep(args.scenario, grid, ["rms_dC", "peak_dC"], client=client)

    rms = np.array([r["rms_dC"] for r in rows]).reshape(len(heights), len(currents))
    best = rms.min(axis=1)
    enough = [currents[np.argmax(rms[k] <= (1 + args.tolerance) * best[k])] for k in range(len(heights))]

    print(f"\n  bump [cm]   rms|dC| at 0 A [mm]   best [mm]   enough current [A] (within {args.tolerance:.0%})")
    for k, h in enumerate(heights):
        print(f"  {h * 100:8.1f}   {rms[k, 0] * 1000:19.2f}   {best[k] * 1000:9.2f}   {enough[k]:18.2f}")

    with open(f"{args.out}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["terrain.height", "current", "rms_dC", "peak_dC"])
        for r in rows:
            w.writerow([r["terrain.height"], r["control.current1"], r["rms_dC"], r["peak_dC"]])
    print(f"\nwrote {args.out}.csv")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no heatmap (pip install matplotlib)")
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    di, dh = currents[1] - currents[0], heights[1] - heights[0]
    extent = [currents[0] - di / 2, currents[-1] + di / 2, (heights[0] - dh / 2) * 100, (heights[-1] + dh / 2) * 100]
    im = ax.imshow(rms * 1000, origin="lower", aspect="auto", extent=extent, cmap="viridis")
    ax.plot(enough, heights * 100, "w^-", label=f"enough (within {args.tolerance:.0%} of the best)")
    ax.set_xlabel("current of both MR dampers [A]")
    ax.set_ylabel("bump height [cm]")
    ax.set_title(f"rms |dC| of the gripper [mm], {args.scenario}")
    ax.legend(loc="upper left", fontsize=8)
    fig.colorbar(im, ax=ax, label="rms |dC| [mm]")
    fig.tight_layout()
    fig.savefig(f"{args.out}.png", dpi=120)
    print(f"wrote {args.out}.png")
    if client is not None:
        client.close()


if __name__ == "__main__":
    main()
