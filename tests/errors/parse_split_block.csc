// As in POV-Ray, #if may choose the opening of a block only when both
// branches open one; a block closed in a second #if is still refused.
#declare Merge = 1;
#if (Merge) merge { #end
  sphere { 0, 1 }
#if (Merge) } #end
