package org.retarget.cli;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.PositionReading;
import org.retarget.skeleton.Skeleton;

/** Reading inputs with user-facing errors. */
final class Inputs {
    private Inputs() {
    }

    /** Reads {@code path}, the position channels below the root read by {@code reading}. */
    static BvhFile read(Path path, PositionReading reading) {
        requireFile(path);
        return BvhReader.read(path, reading);
    }

    /** The skeleton of a file that may have no MOTION section (a rig shipped without motion). */
    static Skeleton readSkeleton(Path path) {
        requireFile(path);
        return BvhReader.readSkeleton(path);
    }

    private static void requireFile(Path path) {
        if (!Files.exists(path)) {
            throw new UserError(ExitCode.IO_ERROR, path + ": no such file");
        }
        if (Files.isDirectory(path)) {
            throw new UserError(ExitCode.USAGE, path + ": is a folder, expected a .bvh file");
        }
    }

    /** {@link #read(Path, PositionReading)}, printing the file's repair warnings to {@code err}. */
    static BvhFile read(Path path, PositionReading reading, PrintWriter err) {
        BvhFile file = read(path, reading);
        printWarnings(file, err);
        return file;
    }

    /**
     * Prints each warning as one line {@code retarget: warning: ...} (whole lines under parallel runs),
     * the one about position channels read as added with the option that reads them otherwise.
     */
    static void printWarnings(BvhFile file, PrintWriter err) {
        synchronized (err) {
            for (String w : file.warnings()) {
                err.println("retarget: warning: " + w + (w.endsWith(PositionReading.ADDED)
                        ? "; --position-channels replace reads them so" : ""));
            }
            err.flush();
        }
    }
}
