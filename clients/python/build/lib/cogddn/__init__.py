"""Python client of CogDDN Studio's HTTP/JSON API (docs/python.md)."""
from .client import ApiError, Client, ConflictError, Frame
from .env import Env

__all__ = ["ApiError", "Client", "ConflictError", "Env", "Frame"]
__version__ = "0.1.0"
