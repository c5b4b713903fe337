"""Projection: run a plan "mentally" in a headless pybullet household world (paper 001, 4.3.1).

Entry points: :func:`app.projection.runner.project` (in-process) and
:class:`app.projection.runner.ProjectionPool` (worker processes).  The result carries an
:class:`app.projection.trace.Trace` with the paper's events and occasions and a query API.
"""
