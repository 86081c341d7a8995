// vlength of a finite vector overflowed to infinity without an error.
#declare L = vlength(<1e200, 1e200, 1e200>);
