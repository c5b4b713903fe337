"""Request and response bodies of ``POST /api/v1/probcog/query`` (pydantic).

The model is the name of a built-in model (``table_setting``) or an inline model in cogito's YAML format
(``model_yaml``); a server-side path is never accepted. :func:`run_request` answers a request; every
:class:`~app.probcog.errors.ProbcogError` it raises is the client's fault (answer 422 with its message).
"""
from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

MAX_MODEL_CHARS = 1_000_000


class ProbcogQueryRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [{
        "model": "table_setting",
        "evidence": ["mealT(M)=Breakfast", "takesPartIn(P1,M)", "name(P1)=Anna",
                     "takesPartIn(P2,M)", "name(P2)=Bert"],
        "queries": ["sitsAtIn(?p,?pl,M)", "usesAnyIn(P1,?u,M)"],
        "method": "auto"}]})

    model: str | None = Field(None, description="name of a built-in model", examples=["table_setting"],
                              max_length=64)
    model_yaml: str | None = Field(None, description="an inline model in cogito-bln/1 YAML",
                                   max_length=MAX_MODEL_CHARS)
    evidence: list[str] = Field(default_factory=list, max_length=2000,
                                description="ground atoms: pred(A,B), !pred(A,B), pred(A)=Value")
    queries: list[str] = Field(..., min_length=1, max_length=200,
                               description="atom patterns; ?x ranges over the constants of its type")
    method: Literal["auto", "exact", "sampling"] = "auto"
    samples: int = Field(20000, ge=100, le=100_000)
    seed: int = Field(0, ge=0)

    @model_validator(mode="after")
    def _one_model(self):
        if (self.model is None) == (self.model_yaml is None):
            raise ValueError("give exactly one of 'model' (a built-in name) or 'model_yaml'")
        from app.probcog.service import BUILTIN_MODELS
        if self.model is not None and self.model not in BUILTIN_MODELS:
            raise ValueError(f"unknown built-in model {self.model!r} (known: {', '.join(BUILTIN_MODELS)})")
        for text in self.evidence + self.queries:
            if len(text) > 300:
                raise ValueError("an atom is at most 300 characters")
        return self


class ProbcogQueryResponse(BaseModel):
    results: dict[str, float] = Field(..., description="P(atom = True), or P(atom = value) keyed atom=value")
    method: Literal["exact", "sampling"]
    algorithm: str
    seconds: float
    ess: float | None = Field(None, description="effective sample size (sampling only)")
    samples: int | None = None


def run_request(req: ProbcogQueryRequest) -> ProbcogQueryResponse:
    """Answer a request (raises ProbcogError on bad model, evidence or queries)."""
    from app.probcog.format import loads_model
    from app.probcog.service import load_model, query
    model = load_model(req.model) if req.model is not None else loads_model(req.model_yaml, "<model_yaml>")
    result = query(model, req.evidence, req.queries, method=req.method, samples=req.samples, seed=req.seed)
    return ProbcogQueryResponse(results=result.results, method=result.method, algorithm=result.algorithm,
                                seconds=result.seconds, ess=result.ess, samples=result.samples)
