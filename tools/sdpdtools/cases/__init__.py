"""Validation cases. Each module defines NAME, SUMMARY, quick(out, v) and full(out, v)."""
