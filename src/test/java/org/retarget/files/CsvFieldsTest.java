package org.retarget.files;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class CsvFieldsTest {
    @Test
    void onlyFieldsWithSeparatorsQuotesOrLineBreaksAreQuoted() {
        assertEquals("LeftHand", CsvFields.quote("LeftHand"));
        assertEquals("mixamorig:Left Hand", CsvFields.quote("mixamorig:Left Hand"));
        assertEquals("", CsvFields.quote(""));
        assertEquals("\"a,b\"", CsvFields.quote("a,b"));
        assertEquals("\"say \"\"hi\"\"\"", CsvFields.quote("say \"hi\""));
        assertEquals("\"two\nlines\"", CsvFields.quote("two\nlines"));
        assertEquals("\"cr\r\"", CsvFields.quote("cr\r"));
    }
}
