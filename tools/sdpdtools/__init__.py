"""Helpers shared by the USER-SDPD tools (validation, benchmarks, analysis)."""
