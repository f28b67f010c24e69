/** Output files that appear whole or not at all: written to a temporary file, then moved into place. */
package org.retarget.files;
