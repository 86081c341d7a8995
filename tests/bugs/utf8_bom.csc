// A UTF-8 byte-order mark before this comment was an "invalid character"
// (issue 18); it is dropped.
#debug "bom ok\n"
