package org.retarget.files;

import java.io.IOException;
import java.nio.file.Path;

/**
 * A JVM that exits in the middle of an atomic write (as on Ctrl-C: shutdown hooks run, the writing
 * thread's {@code finally} does not), for {@link AtomicFileTest}. Argument: the target file.
 */
final class AtomicFileExitProbe {
    private AtomicFileExitProbe() {
    }

    public static void main(String[] args) throws IOException {
        AtomicFile.writeText(Path.of(args[0]), w -> {
            w.write("partial");
            w.flush();
            System.exit(3);
        });
    }
}
