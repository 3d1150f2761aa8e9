"""Post-processing: summary.json, figures, VTK export."""
