/**
 * Output files that appear whole or not at all (written to a temporary file, then moved into place),
 * and the CSV field quoting every CSV output shares.
 */
package org.retarget.files;
