"""No Docker engine runs here: check that what the Dockerfile and compose file run exists."""
import re
from pathlib import Path

import yaml
from typer.testing import CliRunner

from app.cli import app
from app.config import Settings

ROOT = Path(__file__).resolve().parents[2]


def _cli_accepts(argv: list[str]) -> bool:
    assert argv[0] == "cogito"
    result = CliRunner().invoke(app, [*argv[1:], "--help"])
    return result.exit_code == 0


def test_dockerfile_runs_an_existing_command_as_non_root():
    text = (ROOT / "Dockerfile").read_text()
    assert text.startswith("#") and "FROM python:3.11-slim" in text
    cmd = re.search(r'^CMD \[(.*)\]$', text, re.M).group(1)
    argv = [a.strip().strip('"') for a in cmd.split(",")]
    assert _cli_accepts(argv)
    assert re.search(r"^USER (?!root)\w+", text, re.M)
    assert "COGITO_HOST=0.0.0.0" in text
    for copied in re.findall(r"^COPY (\S+)", text, re.M):
        assert (ROOT / copied).exists(), copied


def test_compose_services_run_existing_commands_with_valid_settings():
    spec = yaml.safe_load((ROOT / "compose.yaml").read_text())
    services = spec["services"]
    assert {"postgres", "redis", "api", "worker"} <= set(services)
    for name in ("api", "worker"):
        assert _cli_accepts(services[name]["command"])
        env = {k.removeprefix("COGITO_").lower(): v for k, v in services[name]["environment"].items()}
        assert set(env) <= set(Settings.model_fields), set(env) - set(Settings.model_fields)
        Settings(**env)  # valid values
    assert services["api"]["environment"]["COGITO_QUEUE_BACKEND"] == "redis"
