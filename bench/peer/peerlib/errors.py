"""Errors that the command line reports with exit status 1."""


class PeerError(Exception):
    """Bad input or a failed run; the message names the file, the field and the reason."""
