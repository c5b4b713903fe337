"""PROBCOG: Bayesian logic networks on pgmpy (paper 001, section 5; Jain's ProbCog).

- :mod:`app.probcog.model` -- typed model specification (domains, predicates, fragments, aggregators,
  hard constraints); :mod:`app.probcog.logic` -- first-order formulas of constraints and preconditions.
- :mod:`app.probcog.format` -- cogito's own YAML format; :mod:`app.probcog.probcog_format` -- ProbCog's
  ``.blnd``/``.blnl``/``.xml``/``.blogdb``; :mod:`app.probcog.database` -- ground-atom databases.
- :mod:`app.probcog.learn` -- maximum likelihood by counting (optional Dirichlet/BDeu smoothing).
- :mod:`app.probcog.ground` -- grounding to a mixed network, evidence reduction, components.
- :mod:`app.probcog.infer` -- exact elimination with pgmpy and MAP; :mod:`app.probcog.sampling` --
  likelihood weighting and SampleSearch.
- :mod:`app.probcog.likely_let` -- the plan language's ``likely-let``.
- :mod:`app.probcog.service` -- ``query``, ``load_model``, ``load_default_model``, ``relearn`` for the
  service; :mod:`app.probcog.schemas` -- the REST bodies.

Imports nothing else of ``app``; every error is a :class:`app.probcog.errors.ProbcogError`. pgmpy is
imported lazily (inside inference), so importing this package is cheap.
"""
