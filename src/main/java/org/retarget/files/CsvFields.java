package org.retarget.files;

/** CSV fields as RFC 4180 writes them, shared by every CSV the tool writes. */
public final class CsvFields {
    private CsvFields() {
    }

    /**
     * {@code field} as one CSV field: unchanged unless it holds a comma, a double quote or a line
     * break, else in double quotes with each double quote doubled ({@code a"b,c} → {@code "a""b,c"}).
     */
    public static String quote(String field) {
        for (int i = 0; i < field.length(); i++) {
            char c = field.charAt(i);
            if (c == ',' || c == '"' || c == '\n' || c == '\r') {
                return '"' + field.replace("\"", "\"\"") + '"';
            }
        }
        return field;
    }
}
