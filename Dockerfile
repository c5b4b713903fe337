# cogito: API + embedded job consumer by default; `cogito worker` for extra consumers.
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 \
    COGITO_HOST=0.0.0.0 COGITO_PORT=8000 \
    COGITO_DATABASE_URL=sqlite:////srv/cogito/var/cogito.db \
    COGITO_DATA_DIR=/srv/cogito/var/data COGITO_CACHE_DIR=/srv/cogito/var/cache

RUN apt-get update && apt-get install -y --no-install-recommends build-essential \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --create-home --uid 10001 cogito

WORKDIR /srv/cogito
COPY pyproject.toml README.md ./
COPY app ./app
COPY migrations ./migrations
RUN pip install --upgrade pip && pip install -e . \
    && mkdir -p var && chown -R cogito:cogito /srv/cogito

USER cogito
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s CMD python -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/health')"
CMD ["cogito", "serve"]
