"""The one exception type of tools/sweep: a user-facing error, printed as one
line `sweep: error: ...`, exit status `code` (2: bad input or usage)."""


class SweepError(Exception):
    def __init__(self, message, code=2):
        super().__init__(message)
        self.code = code
