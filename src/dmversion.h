/*
 * dmversion.h - the release (the Makefile reads its VERSION from here)
 * and the dm(5) format version the tools read and write.
 */
#ifndef DM_VERSION_H
#define DM_VERSION_H

#define DM_VERSION "0.2"
#define DM_FORMAT 1

#endif
