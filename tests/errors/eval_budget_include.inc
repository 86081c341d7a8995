#declare Included = 1;
