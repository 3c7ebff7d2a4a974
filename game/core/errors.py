"""User-facing errors: one clear line, exit code 2, never a traceback."""


class UserError(Exception):
    """Bad input from a user (a level, an input file, an asset, an argument).

    The message is one line that names the file and, where there is one, the field.
    The command line prints it and exits with code 2.
    """

    exit_code = 2

    def __init__(self, message: str):
        super().__init__(message.replace("\n", " "))
