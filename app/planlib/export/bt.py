"""The plan as a py_trees behaviour tree, for tools that speak behaviour trees.

``seq`` -> Sequence, ``par`` -> Parallel (success on all), ``try-in-order`` -> Selector,
``with-failure-handling`` -> Retry decorator, goals / for-each / likely-let -> a Sequence named
after them, process-module actions -> :class:`ActionLeaf`, a goal without a method -> a Failure leaf.  A leaf runs its action through the
``execute`` callback given (the caller's process modules, e.g. the projection); it returns True
for success.  Without a callback the tree can be drawn and inspected but not ticked.
"""
from __future__ import annotations

from collections.abc import Callable

import py_trees

from app.planlib.errors import ExportError
from app.planlib.plan import ForEach, Node, Par, Primitive, Seq, TryInOrder, WithFailureHandling
from app.planlib.tree import Plan

Execute = Callable[[Primitive], bool]


class ActionLeaf(py_trees.behaviour.Behaviour):
    """One process-module action; ``node`` is the plan node it stands for."""

    def __init__(self, node: Primitive, execute: Execute | None) -> None:
        super().__init__(name=f"{node.verb} [{node.id}]")
        self.node = node
        self.execute = execute

    def update(self) -> py_trees.common.Status:
        if self.execute is None:
            raise ExportError(f"behaviour tree leaf {self.name} was ticked without an execute callback")
        ok = self.execute(self.node)
        return py_trees.common.Status.SUCCESS if ok else py_trees.common.Status.FAILURE


def _build(node: Node, execute: Execute | None) -> py_trees.behaviour.Behaviour:
    name = f"{node.name()} [{node.id}]"
    if isinstance(node, Primitive):
        return ActionLeaf(node, execute)
    kids = [_build(k, execute) for k in node.children()]
    if isinstance(node, WithFailureHandling):
        if not kids:
            raise ExportError(f"with-failure-handling {node.id} has no body")
        return py_trees.decorators.Retry(name=name, child=kids[0], num_failures=node.retries + 1)
    if isinstance(node, ForEach) and not isinstance(node.items, tuple):
        raise ExportError(f"for-each {node.id} iterates over {node.items}: bind and unroll it first")
    if isinstance(node, Par):
        return py_trees.composites.Parallel(name=name, policy=py_trees.common.ParallelPolicy.SuccessOnAll(),
                                            children=kids)
    if isinstance(node, TryInOrder):
        return py_trees.composites.Selector(name=name, memory=True, children=kids)
    if not kids and not isinstance(node, Seq):  # a goal without a method: a gap that fails when run
        return py_trees.behaviours.Failure(name=f"{name} (no method)")
    return py_trees.composites.Sequence(name=name, memory=True, children=kids)


def to_behaviour_tree(plan: Plan, execute: Execute | None = None) -> py_trees.trees.BehaviourTree:
    """A py_trees tree mirroring ``plan``; ``for-each`` loops must be unrolled first."""
    from app.planlib.tree import unroll_for_each
    plan = unroll_for_each(plan) if any(isinstance(n, ForEach) and isinstance(n.items, tuple)
                                        for n in plan.nodes()) else plan
    return py_trees.trees.BehaviourTree(_build(plan.root, execute))


def leaves(tree: py_trees.trees.BehaviourTree) -> list[ActionLeaf]:
    return [b for b in tree.root.iterate() if isinstance(b, ActionLeaf)]


def render_bt(plan: Plan) -> str:
    """An ASCII drawing of the behaviour tree."""
    return py_trees.display.ascii_tree(to_behaviour_tree(plan).root)
