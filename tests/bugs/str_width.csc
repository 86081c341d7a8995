// str(1, 1e9, 0) blamed the precision for a width out of range (issue 18).
#debug str(1, 1e9, 0)
