"""Service settings from the environment (``SWIVEL_*``; ``HOST`` and ``PORT`` are accepted too)."""

from __future__ import annotations

from pydantic import AliasChoices, Field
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

    @property
    def api_key_list(self) -> tuple[str, ...]:
        return _split(self.api_keys)

    @property
    def cors_origin_list(self) -> tuple[str, ...]:
        return _split(self.cors_origins)
