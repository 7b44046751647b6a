"""Where a student's file's children are started and stopped: off the window's thread, on one thread of their own,
with a spare child starting (Python and Taichi) ahead of the next load."""

import queue
import threading

from .child import Child


class Launcher:
    """Starts and stops children off the window's thread (a start forks a process, a stop waits for one), on one
    thread that lives as long as this: bwrap --die-with-parent kills its sandbox when the *thread* that started it
    ends (PR_SET_PDEATHSIG), so a child started from a passing thread would die with it."""

    def __init__(self):
        self.spare = None  # a child with Taichi starting, for the next load
        self._lock, self._jobs, self.closed = threading.Lock(), queue.Queue(), False
        self._worker = threading.Thread(target=self._serve, daemon=True)
        self._worker.start()

    def later(self, work):
        self._jobs.put(work)

    def _serve(self):
        while (work := self._jobs.get()) is not None:
            work()

    def retire(self, child):
        self.later(child.close)

    def start_spare(self):
        def start():
            child = Child()
            with self._lock:
                if self.spare is None and not self.closed:
                    self.spare, child = child, None
            if child is not None:
                child.close()

        self.later(start)

    def take_spare(self):
        """The spare if it is there, else a child started now."""
        with self._lock:
            child, self.spare = self.spare, None
        return child or Child()

    def close(self):
        """Do the starts and stops asked for so far, end the thread, and close the spare."""
        with self._lock:
            self.closed = True  # a spare still starting closes itself
        self._jobs.put(None)
        self._worker.join()
        if self.spare is not None:
            self.spare.close()
            self.spare = None
