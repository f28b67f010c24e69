package org.retarget.pipeline;

/**
 * How a long task shows how far it got: a progress bar on a terminal, nothing elsewhere (the
 * command line decides which, once).
 */
@FunctionalInterface
public interface Progress {
    /** Shows nothing. */
    Progress NONE = (task, total) -> Tracker.NONE;

    /** Starts showing {@code task} of {@code total} steps; the tracker is closed when it ends. */
    Tracker start(String task, long total);

    /** One task's progress. */
    interface Tracker extends AutoCloseable {
        /** Tracks nothing. */
        Tracker NONE = new Tracker() {
            @Override
            public void stepTo(long done) {
            }

            @Override
            public void close() {
            }
        };

        /** {@code done} of the task's steps are done. */
        void stepTo(long done);

        @Override
        void close();
    }
}
