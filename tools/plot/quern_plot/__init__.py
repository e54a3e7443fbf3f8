"""quern_plot: figures from Quern's run, comparison and sweep folders (docs/outputs.md).

    /usr/bin/python3 -m quern_plot RUN_DIR [--out OUT_DIR] [--times T1,T2 ...] [--point P]
    /usr/bin/python3 -m quern_plot --compare RUN_DIR RUN_DIR [...] --out OUT_DIR
    /usr/bin/python3 -m quern_plot --sweep SWEEP_DIR [--out OUT_DIR]
    /usr/bin/python3 -m quern_plot --report RUN_COMPARE_OR_SWEEP_DIR [--out OUT_DIR]

with tools/plot on PYTHONPATH (`quern plot` sets it). Modules, in the order a run is drawn:

    errors        RunFolderError, UsageError, warn
    tables        CSV and JSON readers that name the file, the column and the line
    fdi, regions  FDI tooth numbers; region names, colours and the regions that may be summed
    run_folder    a run folder as one time series per region (Run)
    guidance      guidance.csv: the engine's guidance at every output time
    vtk_frames    the contacts/ frames (VTK XML PolyData) and the surfaces' nodes in them
    frame         the run's anatomical axes (Frame)
    points        which point of a region's resultant is drawn: pierce, centroid or seed
    style         shared figure helpers
    tooth_positions                   crown centroids and the occlusal map's frame
    fig4, fig5, fig6, occlusal_map   the single-run figures
    muscles       with muscles.csv: muscle forces, joint and bite forces (the seed's Fig 9)
    times_table   the --times tables
    compare, sweep                   --compare and --sweep
    functional_crown                 a functional-crown study folder: the material removed
    html, report  --report: one self-contained report.html, its tables naming their files
    cli           the command line

Needs Debian's python3 with python3-numpy and python3-matplotlib; no pandas. The engine decides
(guidance, first contact, findings over time); these modules read and draw what it wrote.
"""
