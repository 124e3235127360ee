#!/usr/bin/env python3
"""CMA-ES (Debian's python3-cmaes) drives the ubot oracle: worm-8 with the
wave controller, one batch of episodes per generation.

The optimiser asks for a population, Oracle.evaluate() runs it as one batch
(the GIL released, every core), the optimiser is told the distances. Genes
are searched in [0, 1] each and mapped to their ranges, so one step size fits
all of them.

    PYTHONPATH=build/python python3 python/examples/es_worm8.py --generations 20
"""
import argparse

import numpy as np
from cmaes import CMA

import ubot


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generations", type=int, default=20)
    parser.add_argument("--population", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=None, help="episode length (default: the module file's, 10 s)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()

    oracle = ubot.Oracle("worm-8", controller="wave", seconds=args.seconds)
    lo = np.array([g[1] for g in oracle.gene_ranges])
    hi = np.array([g[2] for g in oracle.gene_ranges])
    cma = CMA(mean=np.full(oracle.gene_count, 0.5), sigma=0.3, bounds=np.tile([0.0, 1.0], (oracle.gene_count, 1)),
              seed=args.seed, population_size=args.population)

    best_distance, best_genes = -np.inf, None
    for generation in range(args.generations):
        x = np.array([cma.ask() for _ in range(cma.population_size)])
        genes = lo + np.clip(x, 0, 1) * (hi - lo)
        r = oracle.evaluate(genes, threads=args.threads)
        # CMA-ES minimises; a diverged robot is worse than one that stays put.
        cost = np.where(r.failed, 1.0, -r.distance)
        cma.tell(list(zip(x, cost)))
        i = int(np.argmin(cost))
        if not r.failed[i] and r.distance[i] > best_distance:
            best_distance, best_genes = r.distance[i], genes[i]
        print(f"generation {generation + 1}: best {-cost[i]:.4f} m, best so far {best_distance:.4f} m")

    if best_genes is None:
        print("every robot diverged")
        return
    names = ", ".join(f"{g[0]} = {v:.4f}" for g, v in zip(oracle.gene_ranges, best_genes))
    print(f"best distance {best_distance:.4f} m in {oracle.seconds:g} s ({names})")


if __name__ == "__main__":
    main()
