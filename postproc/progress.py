"""A one-line progress bar on stderr."""
import sys


def bar(label):
    def show(done, total):
        width = 30
        filled = int(width * done / max(total, 1))
        sys.stderr.write("\r{} [{}{}] {}/{}".format(label, "#" * filled, "." * (width - filled), done, total))
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show
