# PostgreSQL for the plan library, Redis for the job queue, one API and two workers.
services:
  postgres:
    image: postgres:16
    environment:
      POSTGRES_USER: cogito
      POSTGRES_PASSWORD: cogito
      POSTGRES_DB: cogito
    volumes: [pgdata:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U cogito"]
      interval: 5s
      retries: 10

  redis:
    image: redis:7
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      retries: 10

  api:
    build: .
    command: ["cogito", "serve"]
    environment: &cogito-env
      COGITO_DATABASE_URL: postgresql+psycopg://cogito:cogito@postgres:5432/cogito
      COGITO_QUEUE_BACKEND: redis
      COGITO_REDIS_URL: redis://redis:6379/0
      COGITO_EMBEDDED_WORKER: "0"
    ports: ["8000:8000"]
    depends_on:
      postgres: {condition: service_healthy}
      redis: {condition: service_healthy}

  worker:
    build: .
    command: ["cogito", "worker"]
    environment: *cogito-env
    deploy:
      replicas: 2
    depends_on:
      api: {condition: service_started}

volumes:
  pgdata:
