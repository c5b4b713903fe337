"""The plan library's repository layer: every read and write of plans, versions and how-tos.

Routes, jobs, benchmarks and tests fill and browse the library only through these functions, so
the rules live in one place: versions are numbered 1, 2, ... per plan (unique), a new version
updates the plan's ``latest_version`` and status in the same transaction, and listing pages
always come with the total.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from typing import Any, Sequence

from sqlalchemy import func, or_, select, update
from sqlalchemy.orm import Session

from app.models import FormalInstructions, HowTo, Observation, Plan, PlanStatus, PlanVersion, ProbModel


class NotFound(LookupError):
    """The requested row does not exist; the message says which."""


@dataclass(frozen=True)
class Page:
    items: Sequence[Any]
    total: int
    limit: int
    offset: int


# --- how-tos ----------------------------------------------------------------------------


def content_digest(steps: list[Any]) -> str:
    return hashlib.sha256(json.dumps(steps, sort_keys=True, ensure_ascii=False).encode()).hexdigest()


def upsert_howto(session: Session, *, source: str, title: str, steps: list[Any]) -> HowTo:
    """Store a how-to once per (source, content); a re-import of the same page reuses the row."""
    digest = content_digest(steps)
    row = session.scalar(select(HowTo).where(HowTo.source == source, HowTo.content_digest == digest))
    if row is None:
        row = HowTo(source=source, content_digest=digest, title=title, steps=steps)
        session.add(row)
        session.flush()
    return row


def add_formal_instructions(session: Session, howto: HowTo, *, task_concept: str, formal: dict[str, Any],
                            missing_roles: dict[str, Any]) -> FormalInstructions:
    row = FormalInstructions(howto_id=howto.id, task_concept=task_concept, formal=formal, missing_roles=missing_roles)
    session.add(row)
    session.flush()
    return row


# --- plans ------------------------------------------------------------------------------


def create_plan(session: Session, *, task_concept: str, signature: str = "", scene: str = "", title: str = "",
                howto_id: int | None = None, status: PlanStatus = PlanStatus.imported) -> Plan:
    plan = Plan(task_concept=task_concept, signature=signature, scene=scene, title=title, howto_id=howto_id,
                status=status, latest_version=0)
    session.add(plan)
    session.flush()
    return plan


def add_version(session: Session, plan: Plan, *, plan_json: dict[str, Any], status: PlanStatus | None = None,
                parent_version: int | None = None, projected_duration: float | None = None,
                flaws: list[Any] | None = None, transformations: list[Any] | None = None) -> PlanVersion:
    """Append version ``latest + 1``; the row lock / unique constraint keeps numbers unique under races."""
    if parent_version is not None and not (1 <= parent_version <= plan.latest_version):
        raise ValueError(f"plan {plan.id} has no version {parent_version} to derive from")
    number = plan.latest_version + 1
    # Compare-and-set on latest_version: a concurrent writer makes this update match no row.
    result = session.execute(update(Plan).where(Plan.id == plan.id, Plan.latest_version == plan.latest_version)
                             .values(latest_version=number, **({"status": status} if status else {})))
    if result.rowcount != 1:
        raise RuntimeError(f"plan {plan.id} was changed concurrently; retry")
    version = PlanVersion(plan_id=plan.id, version=number, parent_version=parent_version, plan_json=plan_json,
                          projected_duration=projected_duration, flaws=flaws or [],
                          transformations=transformations or [])
    session.add(version)
    session.flush()
    session.refresh(plan)
    return version


def get_plan(session: Session, plan_id: int) -> Plan:
    plan = session.get(Plan, plan_id)
    if plan is None:
        raise NotFound(f"plan {plan_id} does not exist")
    return plan


def list_plans(session: Session, *, task_concept: str | None = None, status: PlanStatus | None = None,
               q: str | None = None, scene: str | None = None, limit: int = 20, offset: int = 0) -> Page:
    conditions = []
    if task_concept:
        conditions.append(Plan.task_concept == task_concept)
    if status:
        conditions.append(Plan.status == status)
    if scene:
        conditions.append(Plan.scene == scene)
    if q:
        pattern = "%" + q.replace("\\", "\\\\").replace("%", "\\%").replace("_", "\\_") + "%"
        conditions.append(or_(Plan.title.ilike(pattern, escape="\\"), Plan.task_concept.ilike(pattern, escape="\\")))
    total = session.scalar(select(func.count()).select_from(Plan).where(*conditions)) or 0
    items = session.scalars(select(Plan).where(*conditions).order_by(Plan.id.desc()).limit(limit).offset(offset)).all()
    return Page(items=items, total=total, limit=limit, offset=offset)


def find_plans_by_command(session: Session, task_concept: str, signature: str, scene: str = "") -> Sequence[Plan]:
    """The plan library lookup: plans for this command, best status first, newest first."""
    order = {PlanStatus.optimized: 0, PlanStatus.debugged: 1, PlanStatus.schema: 2, PlanStatus.flawed: 3,
             PlanStatus.imported: 4}
    plans = session.scalars(select(Plan).where(Plan.task_concept == task_concept, Plan.signature == signature,
                                               Plan.scene == scene)).all()
    return sorted(plans, key=lambda p: (order[p.status], -p.id))


def list_versions(session: Session, plan_id: int) -> Sequence[PlanVersion]:
    get_plan(session, plan_id)
    return session.scalars(select(PlanVersion).where(PlanVersion.plan_id == plan_id)
                           .order_by(PlanVersion.version)).all()


def get_version(session: Session, plan_id: int, number: int) -> PlanVersion:
    get_plan(session, plan_id)
    row = session.scalar(select(PlanVersion).where(PlanVersion.plan_id == plan_id, PlanVersion.version == number))
    if row is None:
        raise NotFound(f"plan {plan_id} has no version {number}")
    return row


# --- the plan library's storage (planlib.library.PlanStore over these tables) ------------


class SqlPlanStore:
    """``app.planlib.library.PlanStore`` on the service database, inside the caller's session.

    The library speaks plan JSON text; the table keeps it as a JSON document.  Several plans
    may answer one command (one per imported how-to): the best status, then the newest, wins.
    """

    def __init__(self, session: Session):
        self.session = session

    def find_plan(self, task_concept: str, signature: str, scene: str):
        plans = find_plans_by_command(self.session, task_concept, signature, scene)
        return self.latest_version(plans[0].id) if plans else None

    def save_version(self, task_concept, signature, scene, plan_json, status, parent_version,
                     projected_duration, flaws, transformations) -> tuple[int, int]:
        plans = find_plans_by_command(self.session, task_concept, signature, scene)
        data = json.loads(plan_json)
        plan = plans[0] if plans else create_plan(self.session, task_concept=task_concept, signature=signature,
                                                  scene=scene, title=_title_of(data, task_concept),
                                                  status=PlanStatus(status))
        version = add_version(self.session, plan, plan_json=data, status=PlanStatus(status),
                              parent_version=parent_version, projected_duration=projected_duration,
                              flaws=[dict(f) for f in flaws], transformations=[dict(t) for t in transformations])
        return plan.id, version.version

    def latest_version(self, plan_id: int):
        from app.planlib.library import StoredPlan
        plan = self.session.get(Plan, plan_id)
        if plan is None or plan.latest_version == 0:
            return None
        row = get_version(self.session, plan_id, plan.latest_version)
        return StoredPlan(plan_id=plan.id, version=row.version, task_concept=plan.task_concept,
                          signature=plan.signature, scene=plan.scene,
                          plan_json=_canonical(row.plan_json), status=plan.status.value,
                          parent_version=row.parent_version, projected_duration=row.projected_duration,
                          flaws=tuple(row.flaws), transformations=tuple(row.transformations))


def _canonical(data: Any) -> str:
    """Plan JSON text as planlib writes it (sorted keys, no spaces), so a stored plan round-trips."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False)


def _title_of(data: dict[str, Any], fallback: str) -> str:
    """The plan's ``("title", ...)`` meta entry (plans keep their title there), else the task."""
    meta = data.get("meta") if isinstance(data, dict) else None
    for entry in meta or ():
        if isinstance(entry, (list, tuple)) and len(entry) == 2 and entry[0] == "title" and entry[1]:
            return str(entry[1])
    return fallback


# --- probabilistic models and their observations ----------------------------------------


def observation_episode_ids(session: Session, model_name: str) -> set[str]:
    rows = session.scalars(select(Observation.episode).where(Observation.model_name == model_name)).all()
    return set(rows)


def add_observations(session: Session, model_name: str, episodes: list[tuple[str, list[dict[str, Any]]]],
                     source: str) -> int:
    """Store observed episodes (id, ground atoms); an id stored before is refused, nothing is written."""
    taken = observation_episode_ids(session, model_name)
    clashes = sorted({eid for eid, _ in episodes} & taken)
    if clashes:
        raise ValueError(f"episode ids already stored for {model_name}: {', '.join(clashes[:10])}")
    for eid, atoms in episodes:
        session.add(Observation(model_name=model_name, episode=eid, atoms=atoms, source=source))
    session.flush()
    return len(episodes)


def observation_rows(session: Session, model_name: str) -> list[tuple[str, list[str], str]]:
    """All stored ground atoms of a model as (predicate, args, value) rows, oldest first."""
    rows: list[tuple[str, list[str], str]] = []
    for obs in session.scalars(select(Observation).where(Observation.model_name == model_name)
                               .order_by(Observation.id)):
        rows.extend((a["predicate"], list(a["args"]), a["value"]) for a in obs.atoms)
    return rows


def count_observations(session: Session, model_name: str) -> int:
    return session.scalar(select(func.count()).select_from(Observation)
                          .where(Observation.model_name == model_name)) or 0


def save_prob_model(session: Session, name: str, text: str, trained_on: int) -> ProbModel:
    row = session.scalar(select(ProbModel).where(ProbModel.name == name))
    if row is None:
        row = ProbModel(name=name, spec={}, trained_on=0)
        session.add(row)
    row.spec = {"format": "cogito-bln/1", "text": text}
    row.trained_on = trained_on
    session.flush()
    return row


def stored_prob_model_text(session: Session, name: str) -> str | None:
    row = session.scalar(select(ProbModel).where(ProbModel.name == name))
    return row.spec.get("text") if row is not None else None
