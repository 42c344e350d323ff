"""A one-line progress bar on stderr; when stderr is not a terminal (a log, a pipe), one line
when the work is done instead of a redrawn bar."""
import sys


def bar(label):
    interactive = sys.stderr.isatty()

    def show(done, total):
        if not interactive:
            if done >= total:
                sys.stderr.write("{}: {}/{}\n".format(label, done, total))
                sys.stderr.flush()
            return
        width = 30
        filled = int(width * done / max(total, 1))
        sys.stderr.write("\r{} [{}{}] {}/{}".format(label, "#" * filled, "." * (width - filled), done, total))
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show
