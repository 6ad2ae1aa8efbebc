"""Mooring lines: line types, multi-segment lines, systems of lines on a vessel."""
