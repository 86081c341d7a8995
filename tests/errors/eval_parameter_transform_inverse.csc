#declare T = transform { rotate 30 * y invrse }
box { 0, 1 transform T }
