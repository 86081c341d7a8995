box { 0, 1 transform { rotate 45 * y translat x } }
