"""``POST /probcog/query``: marginals of ground atoms under a Bayesian logic network."""
from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from app.api.schemas import ErrorOut
from app.probcog.schemas import ProbcogQueryRequest, ProbcogQueryResponse

router = APIRouter(prefix="/probcog", tags=["probcog"])


@router.post("/query", response_model=ProbcogQueryResponse, summary="Query a Bayesian logic network",
             responses={422: {"model": ErrorOut, "description": "bad model, evidence or query"}})
def probcog_query(body: ProbcogQueryRequest):
    from app.probcog.errors import ProbcogError
    from app.probcog.schemas import run_request
    try:
        return run_request(body)
    except ProbcogError as exc:
        return JSONResponse({"detail": str(exc)}, status_code=422)
