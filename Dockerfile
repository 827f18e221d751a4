# Swivel HTTP service. Installs exactly as `make serve` does (Makefile INSTALL_RUNTIME, same constraints).
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1
WORKDIR /app
COPY pyproject.toml constraints.txt README.md ./
COPY swivel ./swivel
RUN pip install --no-cache-dir -c constraints.txt -e . \
    && useradd --create-home --uid 10001 swivel
USER swivel
# Compile the numba kernels into the image (~/.cache/swivel) so that containers start warm.
RUN python -c "from swivel.models import BUILTIN_MODEL_IDS; from swivel.service.app import warm; warm(BUILTIN_MODEL_IDS, [])"

EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=3s --start-period=10s --retries=3 \
    CMD python -c "import urllib.request, sys; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=2).status == 200 else 1)"
CMD ["swivel", "serve", "--host", "0.0.0.0", "--port", "8000"]
