package org.retarget.cli;

/** The process exit codes, listed in {@code --help}. */
public enum ExitCode {
    OK(0, "success"),
    FAILED(1, "internal error (a bug: please report it with --verbose output)"),
    USAGE(2, "bad command line: unknown option, joint or group, bad value, missing argument, output = input"),
    BAD_INPUT(3, "an input file is not valid BVH or joint map (the message names file and line)"),
    IO_ERROR(4, "a file could not be read or written (missing file, permissions, disk)"),
    SOME_FAILED(5, "batch: some files failed, the others were written");

    private final int code;
    private final String meaning;

    ExitCode(int code, String meaning) {
        this.code = code;
        this.meaning = meaning;
    }

    public int code() {
        return code;
    }

    public String meaning() {
        return meaning;
    }
}
