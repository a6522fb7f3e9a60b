"""Python client of CogDDN Studio's HTTP/JSON API (docs/python.md)."""
from .client import ApiError, Client, ConflictError, Frame
from .env import Env
from .score import score

__all__ = ["ApiError", "Client", "ConflictError", "Env", "Frame", "score"]
__version__ = "0.1.0"
