"""cogito's plan language and plan library (paper 001 §3.4 and §4).

- :mod:`~app.planlib.designators` -- object / location / action designators, ``Missing``, ``Var``;
- :mod:`~app.planlib.occasions` -- occasions (Table 1a) and goal statements ``Achieve``, ``Perceive``, ``Perform``;
- :mod:`~app.planlib.plan` -- plan nodes: goals, control structures, process-module actions;
- :mod:`~app.planlib.tree` -- :class:`Plan`: id index, paths, intentions, structure-sharing edits,
  variable substitution, ``bind_likely_lets``, ``unroll_for_each``;
- :mod:`~app.planlib.resolution` / :mod:`~app.planlib.rules` -- reasoning rules that ground designators;
- :mod:`~app.planlib.serialize` -- canonical JSON;
- :mod:`~app.planlib.methods` -- goal methods (the generic plans), data-driven;
- :mod:`~app.planlib.generate` -- plans from the importer's formal instructions;
- :mod:`~app.planlib.complete` -- the defaults stage of plan completion (discourse-context rules, recorded);
- :mod:`~app.planlib.table_setting` -- the default table-setting plan (paper §6.2);
- :mod:`~app.planlib.library` -- plan schemas and the plan library over a ``PlanStore``;
- :mod:`~app.planlib.export` -- s-expression, py_trees behaviour tree, VirtualHome program.

Imports only :mod:`app.kb` and :mod:`app.importer.types`.
"""
from app.planlib.designators import (ActionDesig, Designator, LocationDesig, Missing, ObjectDesig, Var,
                                     a_location, an_action, an_object, region_of, to_reach, to_see)
from app.planlib.errors import (CompletionError, DesignatorError, ExportError, GenerationError, LibraryError, MethodError,
                                NodeNotFound, NoSolution, PlanJSONError, PlanLibError, PlanStructureError)
from app.planlib.occasions import (ROBOT, Achieve, Attached, Contact, Contains, GoalSpec, IsOpen, Loc,
                                   Moving, Not, ObjectInHand, ObjectVisible, Occasion, Perceive, Perform,
                                   Supporting, SwitchedOn)
from app.planlib.plan import (Close, Detect, Fill, Flip, ForEach, Goal, IdGen, LikelyLet, LikelyLetSpec,
                              Navigate, Node, Open, Par, PickUp, Pour, Primitive, PutDown, Seq, Stir,
                              TryInOrder, TurnOff, TurnOn, Wait, WithFailureHandling)
from app.planlib.resolution import Belief, Resolution, Rule, RuleRegistry, Solution
from app.planlib.rules import builtin_registry, resolve
from app.planlib.serialize import from_json, plan_from_dict, plan_to_dict, to_json
from app.planlib.tree import (PLAN_SCHEMA_VERSION, Param, Plan, bind_likely_lets, substitute_node,
                              substitute_plan, unroll_for_each)
from app.planlib.methods import METHODS, goal_key, goal_node, method, method_for
from app.planlib.generate import goals_for_action, object_designator, plan_from_howto
from app.planlib.complete import AppliedDefault, Completion, StillMissing, complete_plan
from app.planlib.library import (ANY_SCENE, Command, LibraryEntry, PlanLibrary, PlanSchema, PlanStore,
                                 StoredPlan, signature_of)
from app.planlib.table_setting import (default_table_setting_plan, seat_designator, table_setting_schema)
from app.planlib.export import export, to_behaviour_tree, to_sexpr, to_virtualhome

__all__ = [n for n in dir() if not n.startswith("_") and n not in {
    "designators", "errors", "occasions", "plan", "resolution", "rules", "serialize", "tree", "methods",
    "generate", "complete", "library", "table_setting", "vocab"}]
