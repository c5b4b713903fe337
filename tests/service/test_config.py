import pytest

from app.config import SettingsError, load_settings


def test_defaults_are_the_embedded_service(monkeypatch):
    for var in ("COGITO_DATABASE_URL", "COGITO_QUEUE_BACKEND"):
        monkeypatch.delenv(var, raising=False)
    s = load_settings()
    assert s.database_url == "sqlite:///var/cogito.db"
    assert s.queue_backend == "sqlite"
    assert s.sqlite_path is not None and s.sqlite_path.name == "cogito.db"


@pytest.mark.parametrize("var,value", [
    ("COGITO_QUEUE_BACKEND", "rabbit"),
    ("COGITO_PORT", "99999"),
    ("COGITO_DATABASE_URL", "mysql://x"),
    ("COGITO_FETCH_MAX_BYTES", "-1"),
])
def test_bad_value_names_the_variable(monkeypatch, var, value):
    monkeypatch.setenv(var, value)
    with pytest.raises(SettingsError) as err:
        load_settings()
    assert var in str(err.value)
    assert value in str(err.value)


def test_plain_postgresql_url_uses_psycopg3(monkeypatch):
    monkeypatch.setenv("COGITO_DATABASE_URL", "postgresql://u@127.0.0.1/test")
    assert load_settings().database_url.startswith("postgresql+psycopg://")


def test_allow_hosts_are_parsed(monkeypatch):
    monkeypatch.setenv("COGITO_FETCH_ALLOW_HOSTS", " 127.0.0.1, LocalHost ,")
    assert load_settings().allow_hosts == {"127.0.0.1", "localhost"}


def test_cli_reports_bad_setting_without_traceback(monkeypatch):
    from typer.testing import CliRunner

    from app.cli import app
    from app.config import get_settings
    monkeypatch.setenv("COGITO_QUEUE_BACKEND", "rabbit")
    get_settings.cache_clear()
    result = CliRunner().invoke(app, ["db", "upgrade"])
    get_settings.cache_clear()
    assert result.exit_code == 2
    assert "COGITO_QUEUE_BACKEND" in result.output
    assert "Traceback" not in result.output
