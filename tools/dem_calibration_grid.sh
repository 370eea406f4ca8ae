#!/bin/sh
# The DEM points of issue 17's calibration (docs/dem.md "Calibration"): thirty-six (e, mu) pairs,
# reduced settings (N = 1000, 3 + 12 units of strain, 6 blocks of 2), one point at a time,
# serial lmp under nice.  Each pair's points go to results/dem-cal/e<e>_mu<mu>/ (resumable).
# Phase 5 runs (e, mu) = (0.8, 0.2), (0.8, 0.4): the first validation pairs, chosen before any of
# their points was run; since validated once, they are calibration data.  Phases 6-9 validated
# the following refits the same way (chosen and run, results unread, before each refit was written
# into both codes; docs/dem.md "Calibration"), phase 9 the network-onset preset on pairs off the
# 0.1 grid (all of its interior pairs were calibration data by then), phase 10 the sharp onset
# refitted on phases 1-9, phase 11 the same constants again (mu = 0.35, and e = 0.85 at
# mu = 0.15, had never been run).  Phase 12 validated the
# preset refitted on phases 1-11 with the fit's quartic term, phase 13 the shipped
# preset (the softened correlation length, refitted on phases 1-12 and the production reruns),
# phase 14 the inelastic contact value c (1 - eps)^(1/2), refitted on phases 1-13, and phase 15
# the same constants again (two of its three kappa* = 1e6 points far below phic at phi = 0.56).
# Phase "production" reruns fifteen states (fourteen at kappa* = 1e6 within about 0.015 of phic
# or below it, one at 1e5) at the DEM's production settings (N = 2000, 5 + 20 units of strain)
# into results/dem-cal-production/; `calibrate` judges a state run twice by its larger run.
# Usage: tools/dem_calibration_grid.sh [phase ...]   (phases: 1-15, production; default 1-4)
set -e
cd "$(dirname "$0")/.."
cs=".venv/bin/compliant-spheres"
reduced="--particles 1000 --transient-strain 3 --averaging-strain 12 --block-strain 2 --no-progress"
pairs="0.7,0.5 0.7,0.1 0.9,0.3 0.7,0.3 0.9,0.5 0.9,0.1"
grid() {  # e mu kappas phis [extra]
    nice -n 10 $cs dem-compare --e "$1" --mu "$2" --kappa "$3" --phi "$4" $reduced $5 \
        --out "results/dem-cal/e$1_mu$2" > /dev/null || true
}
productions() {  # e mu kappa phi ..., at the production settings (dem-compare's defaults)
    while [ $# -ge 4 ]; do
        nice -n 10 $cs dem-compare --e "$1" --mu "$2" --kappa "$3" --phi "$4" --no-progress \
            --out "results/dem-cal-production/e$1_mu$2" > /dev/null || true
        shift 4
    done
}
validate() {  # the grid of a set of new pairs, given as triples: e mu phi-at-kappa*-1e6 ...
    triples="$*"
    for kappa in 1e4 1e3 1e5 1e6; do
        set -- $triples
        while [ $# -ge 3 ]; do
            case $kappa in
                1e4) grid "$1" "$2" 1e4 0.50,0.54,0.56,0.58,0.60,0.62 ;;
                1e6) grid "$1" "$2" 1e6 "$3" "--particles 500" ;;
                *) grid "$1" "$2" "$kappa" 0.50,0.56,0.60,0.62 ;;
            esac
            shift 3
        done
    done
}
for phase in ${*:-1 2 3 4}; do
    case $phase in
        5) validate 0.8 0.2 0.58 0.8 0.4 0.60; continue ;;
        6) validate 0.7 0.4 0.60 0.9 0.2 0.58; continue ;;
        7) validate 0.7 0.2 0.58 0.9 0.4 0.60; continue ;;
        8) validate 0.8 0.1 0.58 0.8 0.3 0.60 0.8 0.5 0.56; continue ;;
        9) validate 0.75 0.15 0.58 0.85 0.25 0.60 0.75 0.45 0.56; continue ;;
        10) validate 0.75 0.25 0.60 0.85 0.45 0.58 0.8 0.15 0.56; continue ;;
        11) validate 0.85 0.15 0.60 0.75 0.35 0.58 0.85 0.35 0.56; continue ;;
        12) validate 0.7 0.35 0.58 0.9 0.15 0.60 0.8 0.45 0.56; continue ;;
        13) validate 0.85 0.1 0.60 0.7 0.15 0.58 0.9 0.25 0.56; continue ;;
        14) validate 0.9 0.35 0.56 0.75 0.1 0.60 0.8 0.25 0.58; continue ;;
        15) validate 0.9 0.45 0.56 0.85 0.2 0.56 0.75 0.3 0.58; continue ;;
        production)
            productions 0.75 0.25 1e6 0.60 0.75 0.35 1e6 0.58 0.7 0.3 1e6 0.58 0.7 0.35 1e6 0.58 \
                0.7 0.4 1e6 0.60 0.85 0.15 1e6 0.60 0.85 0.25 1e6 0.60 0.85 0.45 1e6 0.58 \
                0.8 0.15 1e5 0.60 0.8 0.3 1e6 0.60 0.8 0.4 1e6 0.60 0.9 0.15 1e6 0.60 \
                0.9 0.2 1e6 0.58 0.9 0.3 1e6 0.56 0.9 0.4 1e6 0.60
            continue ;;
    esac
    for pair in $pairs; do
        e=${pair%,*}; mu=${pair#*,}
        case $phase in
            1) grid "$e" "$mu" 1e4 0.50,0.54,0.58,0.62 ;;
            2) grid "$e" "$mu" 1e3 0.56,0.60; grid "$e" "$mu" 1e5 0.56,0.60 ;;
            4) grid "$e" "$mu" 1e4 0.56,0.60; grid "$e" "$mu" 1e3 0.50,0.62
               grid "$e" "$mu" 1e5 0.50,0.62 ;;
        esac
    done
    if [ "$phase" = 3 ]; then
        grid 0.7 0.5 1e6 0.54,0.60 "--particles 500"
    fi
    if [ "$phase" = 4 ]; then
        grid 0.9 0.3 1e6 0.56,0.62 "--particles 500"
        grid 0.7 0.3 1e6 0.58 "--particles 500"
    fi
done
