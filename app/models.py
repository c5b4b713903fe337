"""The plan library's tables (SQLAlchemy 2.0 typed models).

One naming convention for every constraint so Alembic's batch mode on SQLite can find them again.
JSON columns hold the typed values of the stages (plans, formal instructions, flaws) in their
canonical JSON form; the columns that are searched or filtered on are real columns with indexes.
"""
from __future__ import annotations

import enum
import uuid
from datetime import datetime, timezone
from typing import Any

from sqlalchemy import JSON, Enum, Float, ForeignKey, Index, Integer, MetaData, String, Text, UniqueConstraint
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship
from sqlalchemy.types import DateTime, TypeDecorator

NAMING_CONVENTION = {
    "ix": "ix_%(column_0_label)s",
    "uq": "uq_%(table_name)s_%(column_0_N_name)s",
    "ck": "ck_%(table_name)s_%(constraint_name)s",
    "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
    "pk": "pk_%(table_name)s",
}


def utcnow() -> datetime:
    return datetime.now(timezone.utc)


class UTCDateTime(TypeDecorator):
    """Timestamps stored as UTC and always returned timezone-aware (SQLite drops the zone)."""

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_bind_param(self, value, dialect):
        if value is not None and value.tzinfo is None:
            value = value.replace(tzinfo=timezone.utc)
        return value

    def process_result_value(self, value, dialect):
        if value is not None and value.tzinfo is None:
            value = value.replace(tzinfo=timezone.utc)
        return value


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING_CONVENTION)
    type_annotation_map = {datetime: UTCDateTime(), dict[str, Any]: JSON, list[Any]: JSON}


class PlanStatus(str, enum.Enum):
    schema = "schema"          # a plan with open parameters (set-the-table(persons, meal))
    imported = "imported"      # generated from a how-to, not yet projected
    debugged = "debugged"      # projected, its flaws repaired
    optimized = "optimized"    # transformed to be faster and still flawless
    flawed = "flawed"          # projected, flaws remain


class JobState(str, enum.Enum):
    queued = "queued"
    running = "running"
    succeeded = "succeeded"
    failed = "failed"


def _enum(cls: type[enum.Enum], name: str) -> Enum:
    return Enum(cls, name=name, native_enum=False, validate_strings=True, length=16)


class HowTo(Base):
    __tablename__ = "howtos"
    __table_args__ = (UniqueConstraint("source", "content_digest"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    source: Mapped[str] = mapped_column(String(2048))            # URL, or "text:<sha256>"
    content_digest: Mapped[str] = mapped_column(String(64))     # sha256 of the extracted steps
    title: Mapped[str] = mapped_column(String(500))
    steps: Mapped[list[Any]] = mapped_column(JSON)
    fetched_at: Mapped[datetime] = mapped_column(default=utcnow)

    instructions: Mapped[list[FormalInstructions]] = relationship(back_populates="howto", cascade="all, delete-orphan")


class FormalInstructions(Base):
    __tablename__ = "formal_instructions"

    id: Mapped[int] = mapped_column(primary_key=True)
    howto_id: Mapped[int] = mapped_column(ForeignKey("howtos.id", ondelete="CASCADE"), index=True)
    task_concept: Mapped[str] = mapped_column(String(200))
    formal: Mapped[dict[str, Any]] = mapped_column(JSON)        # FormalHowTo as JSON
    missing_roles: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    howto: Mapped[HowTo] = relationship(back_populates="instructions")


class Plan(Base):
    __tablename__ = "plans"
    __table_args__ = (
        Index("ix_plans_command", "task_concept", "signature", "scene"),
        Index("ix_plans_status_id", "status", "id"),
        Index("ix_plans_task_status_id", "task_concept", "status", "id"),
        Index("ix_plans_scene_id", "scene", "id"),
    )

    id: Mapped[int] = mapped_column(primary_key=True)
    task_concept: Mapped[str] = mapped_column(String(200))
    signature: Mapped[str] = mapped_column(String(500), default="")   # parameter names, "meal,persons"
    scene: Mapped[str] = mapped_column(String(100), default="")
    title: Mapped[str] = mapped_column(String(500), default="")
    status: Mapped[PlanStatus] = mapped_column(_enum(PlanStatus, "plan_status"), default=PlanStatus.imported)
    howto_id: Mapped[int | None] = mapped_column(ForeignKey("howtos.id", ondelete="SET NULL"), index=True)
    latest_version: Mapped[int] = mapped_column(Integer, default=0)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, onupdate=utcnow)

    versions: Mapped[list[PlanVersion]] = relationship(back_populates="plan", cascade="all, delete-orphan",
                                                       order_by="PlanVersion.version")


class PlanVersion(Base):
    __tablename__ = "plan_versions"
    __table_args__ = (UniqueConstraint("plan_id", "version"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    plan_id: Mapped[int] = mapped_column(ForeignKey("plans.id", ondelete="CASCADE"))
    version: Mapped[int] = mapped_column(Integer)
    parent_version: Mapped[int | None] = mapped_column(Integer)
    plan_json: Mapped[dict[str, Any]] = mapped_column(JSON)
    projected_duration: Mapped[float | None] = mapped_column(Float)
    flaws: Mapped[list[Any]] = mapped_column(JSON, default=list)
    transformations: Mapped[list[Any]] = mapped_column(JSON, default=list)  # [{"rule", "explanation", ...}]
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    plan: Mapped[Plan] = relationship(back_populates="versions")


class Job(Base):
    __tablename__ = "jobs"
    __table_args__ = (Index("ix_jobs_state_lease", "state", "lease_expires_at"),)

    id: Mapped[str] = mapped_column(String(36), primary_key=True, default=lambda: str(uuid.uuid4()))
    kind: Mapped[str] = mapped_column(String(50))
    state: Mapped[JobState] = mapped_column(_enum(JobState, "job_state"), default=JobState.queued)
    stage: Mapped[str] = mapped_column(String(50), default="queued")
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    error: Mapped[str | None] = mapped_column(Text)
    request: Mapped[dict[str, Any]] = mapped_column(JSON)
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    plan_id: Mapped[int | None] = mapped_column(ForeignKey("plans.id", ondelete="SET NULL"))
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    worker: Mapped[str | None] = mapped_column(String(200))      # "host:pid" of the worker holding the lease
    lease_expires_at: Mapped[datetime | None] = mapped_column()
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    started_at: Mapped[datetime | None] = mapped_column()
    finished_at: Mapped[datetime | None] = mapped_column()
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, onupdate=utcnow)

    events: Mapped[list[JobEvent]] = relationship(back_populates="job", cascade="all, delete-orphan",
                                                  order_by="JobEvent.seq")


class JobEvent(Base):
    __tablename__ = "job_events"
    __table_args__ = (UniqueConstraint("job_id", "seq"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"))
    seq: Mapped[int] = mapped_column(Integer)
    attempt: Mapped[int] = mapped_column(Integer, default=1)
    stage: Mapped[str] = mapped_column(String(50))
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    message: Mapped[str] = mapped_column(Text, default="")
    data: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    job: Mapped[Job] = relationship(back_populates="events")


class ProbModel(Base):
    """A Bayesian logic network in the project's own format, learned from ``observations``."""

    __tablename__ = "prob_models"

    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(String(100), unique=True)
    spec: Mapped[dict[str, Any]] = mapped_column(JSON)
    trained_on: Mapped[int] = mapped_column(Integer, default=0)   # how many observations
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(default=utcnow, onupdate=utcnow)


class Observation(Base):
    """One observed episode (e.g. a meal: who sat where, who used what) as ground atoms."""

    __tablename__ = "observations"
    __table_args__ = (UniqueConstraint("model_name", "episode"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    model_name: Mapped[str] = mapped_column(String(100), index=True)
    episode: Mapped[str] = mapped_column(String(100))            # e.g. the meal id
    atoms: Mapped[list[Any]] = mapped_column(JSON)               # [{"predicate", "args", "value"}]
    source: Mapped[str] = mapped_column(String(200), default="")
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
