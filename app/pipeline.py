"""The whole chain in one place: URL/text → formal instructions → plan → plan library.

Stages built so far: import (fetch, extract, parse, senses, concepts), plan generation and the
recorded defaults of plan completion (version 2 of a plan when any default was applied).
Parameter inference (probcog's likely-let) and the criticize–revise planner (projection, flaws,
transformations) join here when their issues land; until then a plan made by a job is stored
with status ``imported`` and no projected duration — it has not been run in simulation.
"""
from __future__ import annotations

import dataclasses
from typing import Any

from app.config import Settings
from app.jobs import JobContext, JobError, job_handler
from app.models import PlanStatus

PLAN_JOB = "plan"


@dataclasses.dataclass(frozen=True)
class PlanRequest:
    """What a user asks for: a how-to (URL or text) and the context the plan is for."""

    url: str | None = None
    text: str | None = None
    title: str | None = None
    persons: tuple[str, ...] = ()
    meal: str | None = None
    scene: str = "kitchen"

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "PlanRequest":
        ctx = data.get("context") or {}
        return cls(url=data.get("url"), text=data.get("text"), title=data.get("title"),
                   persons=tuple(ctx.get("persons") or ()), meal=ctx.get("meal"), scene=ctx.get("scene") or "kitchen")

    @property
    def signature(self) -> str:
        """The command's parameter signature in the plan library's form ("meal,persons")."""
        from app.planlib.library import signature_of
        return signature_of([name for name, given in (("persons", self.persons), ("meal", self.meal)) if given])

    @property
    def source(self) -> str:
        import hashlib
        if self.url:
            return self.url
        return "text:" + hashlib.sha256((self.text or "").encode()).hexdigest()


def import_url_with(settings: Settings, url: str):
    """Fetch and import a how-to with the service's fetch limits and allow-list."""
    from app.importer.service import import_url
    return import_url(url, allow_hosts=settings.allow_hosts, timeout_connect=settings.fetch_timeout_connect,
                      timeout_read=settings.fetch_timeout_read, max_bytes=settings.fetch_max_bytes,
                      max_redirects=settings.fetch_max_redirects, model=settings.spacy_model)


def import_howto(request: PlanRequest, settings: Settings):
    """The importer stage: a FormalHowTo, or an ImporterError saying what was wrong."""
    from app.importer.service import import_text
    if request.url:
        return import_url_with(settings, request.url)
    return import_text(request.text or "", title=request.title, model=settings.spacy_model)


def warm_up(settings: Settings) -> None:
    """Load the importer's models once in the consumer, before it forks its worker processes."""
    from app.importer.service import get_importer
    get_importer(settings.spacy_model)


def formal_to_json(formal) -> dict[str, Any]:
    return dataclasses.asdict(formal)


@job_handler(PLAN_JOB)
def run_plan_job(ctx: JobContext, data: dict[str, Any]) -> None:
    from app import repository as repo
    from app.importer.errors import ImporterError
    from app.planlib.complete import complete_plan
    from app.planlib.generate import plan_from_howto
    from app.planlib.serialize import plan_to_dict

    request = PlanRequest.from_json(data)
    ctx.progress("import", 0.05, f"importing {request.url or 'text'}")
    try:
        formal = import_howto(request, ctx.settings)
    except ImporterError as exc:
        raise JobError(str(exc)) from exc
    ctx.progress("import", 0.5, f"{len(formal.actions)} actions from {len(formal.steps)} steps",
                 {"actions": len(formal.actions), "missing": {k: list(v) for k, v in formal.missing.items()}})
    plan = plan_from_howto(formal)
    completion = complete_plan(plan)
    defaults = [{"rule": a.rule, "node": a.node_id, "role": a.role, "explanation": a.explanation}
                for a in completion.applied]
    missing = [{"node": m.node_id, "role": m.role} for m in completion.still_missing]
    ctx.progress("plan", 0.8, f"plan generated; {len(defaults)} defaults filled, {len(missing)} gaps left",
                 {"defaults": defaults, "still_missing": missing})

    def write(session) -> dict[str, Any]:
        howto = repo.upsert_howto(session, source=request.source, title=formal.title,
                                  steps=[s.text for s in formal.steps])
        repo.add_formal_instructions(session, howto, task_concept=formal.task, formal=formal_to_json(formal),
                                     missing_roles={k: list(v) for k, v in formal.missing.items()})
        row = repo.create_plan(session, task_concept=formal.task, signature=request.signature,
                               scene=request.scene, title=formal.title, howto_id=howto.id, status=PlanStatus.imported)
        version = repo.add_version(session, row, plan_json=plan_to_dict(plan), flaws=missing)
        if defaults:  # the completed plan is a version of its own: every fill is a recorded rule application
            version = repo.add_version(session, row, plan_json=plan_to_dict(completion.plan), parent_version=1,
                                       flaws=missing, transformations=defaults)
        return {"plan_id": row.id, "version": version.version, "howto_id": howto.id,
                "actions": len(formal.actions), "defaults": len(defaults), "status": PlanStatus.imported.value}

    ctx.commit_result(write)


# --- relearning a probabilistic model from stored observations ----------------------------

RELEARN_JOB = "relearn"


def observations_database(session, name: str):
    """The shipped observations plus every episode stored for ``name`` in the service database."""
    from app import repository as repo
    from app.probcog.database import Database
    from app.probcog.service import load_observations
    stored = Database.from_rows(repo.observation_rows(session, name))
    return load_observations() + stored, repo.count_observations(session, name)


@job_handler(RELEARN_JOB)
def run_relearn_job(ctx: JobContext, data: dict[str, Any]) -> None:
    from app import repository as repo
    from app.db import session_scope
    from app.probcog.errors import ProbcogError
    from app.probcog.format import dumps_model
    from app.probcog.service import BUILTIN_MODELS, load_model, relearn

    name = data["model"]
    if name not in BUILTIN_MODELS:
        raise JobError(f"no model structure named {name!r} to relearn (known: {', '.join(BUILTIN_MODELS)})")
    with session_scope(ctx.settings.database_url) as session:
        database, stored = observations_database(session, name)
    ctx.progress("learn", 0.3, f"counting over {len(database)} ground atoms ({stored} stored episodes)")
    try:
        text = dumps_model(relearn(load_model(name), database))
    except ProbcogError as exc:
        raise JobError(str(exc)) from exc

    def write(session) -> dict[str, Any]:
        row = repo.save_prob_model(session, name, text, trained_on=stored)
        return {"model": row.name, "stored_episodes": stored, "atoms": len(database)}

    ctx.commit_result(write)
