package org.retarget.analysis;

/**
 * The body parts that touch things in everyday motions: hands (with wrists and fingers), the head,
 * knees and feet (with ankles and toes). {@link #NONE} marks every other vertex.
 */
public enum ContactPart {
    HAND, HEAD, KNEE, FOOT, NONE
}
