#macro Log(S)
  #fopen Out "log.txt" append
  #write (Out, S)
#end
Log("x")
