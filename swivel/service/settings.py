"""Service settings from the environment (``SWIVEL_*``; ``HOST`` and ``PORT`` are accepted too)."""

from __future__ import annotations

from typing import Self

from pydantic import AliasChoices, Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

MIB = 1024 * 1024


def _split(value: str) -> tuple[str, ...]:
    return tuple(part.strip() for part in value.split(",") if part.strip())


class Settings(BaseSettings):
    """Every field is the environment variable ``SWIVEL_<NAME>`` (the README has the table)."""

    model_config = SettingsConfigDict(extra="ignore", env_prefix="SWIVEL_")

    host: str = Field("127.0.0.1", validation_alias=AliasChoices("SWIVEL_HOST", "HOST"))
    port: int = Field(8000, ge=1, le=65535, validation_alias=AliasChoices("SWIVEL_PORT", "PORT"))
    log_level: str = Field("info", description="uvicorn's and the access log's level")
    workers: int = Field(1, ge=1, le=64, description="uvicorn worker processes")
    access_log: bool = Field(True, description="one JSON line per request on stderr")
    api_keys: str = Field("", description="comma-separated; when set, every /v1 route needs a Bearer key")
    cors_origins: str = Field("", description="comma-separated allowed origins; empty: no CORS headers")
    max_body_bytes: int = Field(8 * MIB, ge=1024, description="request body cap [bytes]")
    max_batch_poses: int = Field(10_000, ge=1, le=100_000, description="poses per /v1/ik/batch call")
    max_motion_frames: int = Field(100_000, ge=10, description="frames per /v1/motion request or upload")
    max_motion_markers: int = Field(200, ge=6, description="markers per /v1/motion request or upload")
    thread_pool_size: int = Field(8, ge=1, le=256, description="threads running the CPU-bound handlers")
    request_timeout: float = Field(30.0, gt=0, description="deadline per request [s]; then a 504 problem")
    fast_lane: bool = Field(True, description="serve /v1/ik and /v1/fk on the lean path (same answers)")
    graceful_shutdown: int = Field(10, ge=0, description="time in-flight requests get at shutdown [s]")
    # The open internet (swivel.service.server): slow and oversized clients.
    max_header_bytes: int = Field(64 * 1024, ge=1024, le=16 * MIB, description="request line + headers [bytes]")
    header_timeout: float = Field(10.0, gt=0, le=300, description="time to send complete headers [s]; then 408")
    keep_alive_timeout: float = Field(5.0, gt=0, le=300, description="idle keep-alive connections close [s]")
    max_connections: int = Field(4096, ge=16, le=1_000_000, description="open connections; past it a 503")
    # Work budgets (swivel.api.budget), known before the work starts: past one a 413 naming it.
    max_answer_values: int = Field(
        2_000_000, ge=1000, description="numbers in one trajectory or sweep answer (samples x fields)"
    )
    max_sweep_points: int = Field(20_000, ge=10, description="swivel angles of one sweep (2 pi / step)")
    max_path_grid_points: int = Field(
        80_000, ge=65, description="grid points of one Cartesian path (0.5 mm apart, at least 65 per pose pair)"
    )
    max_numeric_iterations: int = Field(64 * 150, ge=1, description="numeric IK: starts x iterations per start at most")
    # Bulkheads (swivel.service.bulkhead): concurrent requests per kind of expensive work, and waiting ones.
    bulkhead_trajectory: int = Field(2, ge=1, description="trajectory plans at once")
    bulkhead_sweep: int = Field(1, ge=1, description="sweeps (data or plots) at once")
    bulkhead_numeric: int = Field(2, ge=1, description="numeric IK solves at once")
    bulkhead_batch: int = Field(2, ge=1, description="batch IK calls at once")
    # Worker processes for trajectories, sweeps and numeric IK (swivel.service.workers); 0: in the server process.
    worker_processes: int = Field(2, ge=0, le=64, description="processes answering the expensive routes")
    worker_nice: int = Field(10, ge=0, le=19, description="their added CPU niceness (cheap routes win the cores)")
    worker_max_rss_mib: int = Field(1024, ge=256, description="a worker past this memory is replaced [MiB]")
    bulkhead_queue: int = Field(4, ge=0, description="requests of each kind that may wait; past it a 503")

    @model_validator(mode="after")
    def _coherent(self) -> Self:
        """Settings that would silently do something else than they say refuse to start."""
        if self.api_keys.strip() and not self.api_key_list:
            raise ValueError("SWIVEL_API_KEYS is set but names no key (only commas and spaces): auth would be off")
        if self.cors_origins.strip() and not self.cors_origin_list:
            raise ValueError("SWIVEL_CORS_ORIGINS is set but names no origin")
        for name in ("trajectory", "sweep", "numeric", "batch"):
            if getattr(self, f"bulkhead_{name}") > self.thread_pool_size:
                raise ValueError(f"SWIVEL_BULKHEAD_{name.upper()} exceeds SWIVEL_THREAD_POOL_SIZE")
        if self.log_level.lower() not in ("critical", "error", "warning", "info", "debug", "trace"):
            raise ValueError(f"SWIVEL_LOG_LEVEL {self.log_level!r} is not a log level")
        return self

    @property
    def worker_max_rss(self) -> int:
        return self.worker_max_rss_mib * MIB

    @property
    def api_key_list(self) -> tuple[str, ...]:
        return _split(self.api_keys)

    @property
    def cors_origin_list(self) -> tuple[str, ...]:
        return _split(self.cors_origins)
