"""Input/output: case files and result files."""
