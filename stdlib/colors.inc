// colors.inc: the colour names POV-Ray users expect, with the values
// POV-Ray 3.7's own colors.inc gives them, so a scene looks the same in
// both programs.  Values are linear (assumed_gamma 1, as POV-Ray 3.7 reads
// them after #version 3.7): rgb 0.5 is half the light of White, which is
// not the middle grey of an sRGB picker.  For a colour picked on screen
// write srgb <...> instead.
//
// Use:  #include "colors.inc"   pigment { color Red }   pigment { Gray50 }
//
// The list: primaries and secondaries; Gray05 .. Gray95 in steps of 0.05;
// the named greys; the common named colours (many, such as Pink and
// Salmon, are darker than their HTML namesakes: they come from an old
// X11/Inventor table, kept for compatibility); metals and woods; and
// POV-Ray's colour-space macros CHSL2RGB, CRGB2HSL, CHSV2RGB, CRGB2HSV.

#ifndef (Colors_Inc_Included)
#declare Colors_Inc_Included = 1;

// primaries, secondaries, black and white
#declare Black   = rgb 0;
#declare White   = rgb 1;
#declare Red     = rgb <1, 0, 0>;
#declare Green   = rgb <0, 1, 0>;
#declare Blue    = rgb <0, 0, 1>;
#declare Yellow  = rgb <1, 1, 0>;
#declare Cyan    = rgb <0, 1, 1>;
#declare Magenta = rgb <1, 0, 1>;
// fully filtering white: a pigment that lets everything through
#declare Clear   = rgbf 1;

// greys by fraction of white
#declare Gray05 = rgb 0.05;
#declare Gray10 = rgb 0.10;
#declare Gray15 = rgb 0.15;
#declare Gray20 = rgb 0.20;
#declare Gray25 = rgb 0.25;
#declare Gray30 = rgb 0.30;
#declare Gray35 = rgb 0.35;
#declare Gray40 = rgb 0.40;
#declare Gray45 = rgb 0.45;
#declare Gray50 = rgb 0.50;
#declare Gray55 = rgb 0.55;
#declare Gray60 = rgb 0.60;
#declare Gray65 = rgb 0.65;
#declare Gray70 = rgb 0.70;
#declare Gray75 = rgb 0.75;
#declare Gray80 = rgb 0.80;
#declare Gray85 = rgb 0.85;
#declare Gray90 = rgb 0.90;
#declare Gray95 = rgb 0.95;

// named greys, both spellings
#declare DimGray    = rgb 0.329412;
#declare DimGrey    = DimGray;
#declare Gray       = rgb 0.752941;
#declare Grey       = Gray;
#declare LightGray  = rgb 0.658824;
#declare LightGrey  = LightGray;
#declare VLightGray = rgb 0.8;
#declare VLightGrey = VLightGray;

// reds, oranges, browns
#declare Brown          = rgb <0.647059, 0.164706, 0.164706>;
#declare Coral          = rgb <1, 0.498039, 0>;
#declare Firebrick      = rgb <0.556863, 0.137255, 0.137255>;
#declare IndianRed      = rgb <0.309804, 0.184314, 0.184314>;
#declare Maroon         = rgb <0.556863, 0.137255, 0.419608>;
#declare Orange         = rgb <1, 0.5, 0>;
#declare OrangeRed      = rgb <1, 0.25, 0>;
#declare Pink           = rgb <0.737255, 0.560784, 0.560784>;
#declare Salmon         = rgb <0.435294, 0.258824, 0.258824>;
#declare Scarlet        = rgb <0.55, 0.09, 0.09>;
#declare Sienna         = rgb <0.556863, 0.419608, 0.137255>;
#declare Tan            = rgb <0.858824, 0.576471, 0.439216>;
#declare Wheat          = rgb <0.847059, 0.847059, 0.74902>;
#declare DarkBrown      = rgb <0.36, 0.25, 0.20>;
#declare MandarinOrange = rgb <0.89, 0.47, 0.20>;

// yellows and greens
#declare Aquamarine        = rgb <0.439216, 0.858824, 0.576471>;
#declare DarkGreen         = rgb <0.184314, 0.309804, 0.184314>;
#declare DarkOliveGreen    = rgb <0.309804, 0.309804, 0.184314>;
#declare ForestGreen       = rgb <0.137255, 0.556863, 0.137255>;
#declare Goldenrod         = rgb <0.858824, 0.858824, 0.439216>;
#declare GreenYellow       = rgb <0.576471, 0.858824, 0.439216>;
#declare Khaki             = rgb <0.623529, 0.623529, 0.372549>;
#declare LimeGreen         = rgb <0.196078, 0.8, 0.196078>;
#declare MediumAquamarine  = rgb <0.196078, 0.8, 0.6>;
#declare MediumForestGreen = rgb <0.419608, 0.556863, 0.137255>;
#declare MediumSeaGreen    = rgb <0.258824, 0.435294, 0.258824>;
#declare MediumSpringGreen = rgb <0.498039, 1, 0>;
#declare PaleGreen         = rgb <0.560784, 0.737255, 0.560784>;
#declare SeaGreen          = rgb <0.137255, 0.556863, 0.419608>;
#declare SpringGreen       = rgb <0, 1, 0.498039>;
#declare YellowGreen       = rgb <0.6, 0.8, 0.196078>;
#declare HuntersGreen      = rgb <0.13, 0.37, 0.31>;

// blues and cyans
#declare CadetBlue       = rgb <0.372549, 0.623529, 0.623529>;
#declare CornflowerBlue  = rgb <0.258824, 0.258824, 0.435294>;
#declare DarkSlateBlue   = rgb <0.119608, 0.137255, 0.556863>;
#declare DarkSlateGray   = rgb <0.184314, 0.309804, 0.309804>;
#declare DarkSlateGrey   = DarkSlateGray;
#declare DarkTurquoise   = rgb <0.439216, 0.576471, 0.858824>;
#declare LightBlue       = rgb <0.74902, 0.847059, 0.847059>;
#declare LightSteelBlue  = rgb <0.560784, 0.560784, 0.737255>;
#declare MediumBlue      = rgb <0.196078, 0.196078, 0.8>;
#declare MediumSlateBlue = rgb <0.498039, 0, 1>;
#declare MediumTurquoise = rgb <0.439216, 0.858824, 0.858824>;
#declare MidnightBlue    = rgb <0.184314, 0.184314, 0.309804>;
#declare Navy            = rgb <0.137255, 0.137255, 0.556863>;
#declare NavyBlue        = Navy;
#declare SkyBlue         = rgb <0.196078, 0.6, 0.8>;
#declare SlateBlue       = rgb <0, 0.498039, 1>;
#declare SteelBlue       = rgb <0.137255, 0.419608, 0.556863>;
#declare SummerSky       = rgb <0.22, 0.69, 0.87>;
#declare Turquoise       = rgb <0.678431, 0.917647, 0.917647>;
#declare RichBlue        = rgb <0.35, 0.35, 0.67>;
#declare NeonBlue        = rgb <0.30, 0.30, 1>;

// purples
#declare BlueViolet      = rgb <0.62352, 0.372549, 0.623529>;
#declare DarkOrchid      = rgb <0.6, 0.196078, 0.8>;
#declare MediumOrchid    = rgb <0.576471, 0.439216, 0.858824>;
#declare MediumVioletRed = rgb <0.858824, 0.439216, 0.576471>;
#declare Orchid          = rgb <0.858824, 0.439216, 0.858824>;
#declare Plum            = rgb <0.917647, 0.678431, 0.917647>;
#declare Thistle         = rgb <0.847059, 0.74902, 0.847059>;
#declare Violet          = rgb <0.309804, 0.184314, 0.309804>;
#declare VioletRed       = rgb <0.8, 0.196078, 0.6>;
#declare DarkPurple      = rgb <0.53, 0.12, 0.47>;
#declare NeonPink        = rgb <1, 0.43, 0.78>;

// metals
#declare Brass      = rgb <0.71, 0.65, 0.26>;
#declare Bronze     = rgb <0.55, 0.47, 0.14>;
#declare Copper     = rgb <0.72, 0.45, 0.20>;
#declare Gold       = rgb <0.8, 0.498039, 0.196078>;
#declare BrightGold = rgb <0.85, 0.85, 0.10>;
#declare OldGold    = rgb <0.81, 0.71, 0.23>;
#declare Silver     = rgb <0.90, 0.91, 0.98>;

// woods
#declare LightWood  = rgb <0.91, 0.76, 0.65>;
#declare MediumWood = rgb <0.65, 0.50, 0.39>;
#declare DarkWood   = rgb <0.52, 0.37, 0.26>;

// the rest of POV-Ray's table: more metals, woods, browns and purples
#declare Bronze2         = rgb <0.65, 0.49, 0.24>;
#declare CoolCopper      = rgb <0.85, 0.53, 0.10>;
#declare GreenCopper     = rgb <0.32, 0.49, 0.46>;
#declare DkGreenCopper   = rgb <0.29, 0.46, 0.43>;
#declare Feldspar        = rgb <0.82, 0.57, 0.46>;
#declare Quartz          = rgb <0.85, 0.85, 0.95>;
#declare Mica            = rgb 0;	// black, as textures.inc expects
#declare MediumGoldenrod = rgb <0.917647, 0.917647, 0.678431>;
#declare SpicyPink       = rgb <1.00, 0.11, 0.68>;
#declare DustyRose       = rgb <0.52, 0.39, 0.39>;
#declare Flesh           = rgb <0.96, 0.80, 0.69>;
#declare SemiSweetChoc   = rgb <0.42, 0.26, 0.15>;
#declare BakersChoc      = rgb <0.36, 0.20, 0.09>;
#declare VeryDarkBrown   = rgb <0.35, 0.16, 0.14>;
#declare DarkTan         = rgb <0.59, 0.41, 0.31>;
#declare NewTan          = rgb <0.92, 0.78, 0.62>;
#declare NewMidnightBlue = rgb <0.00, 0.00, 0.61>;
#declare Med_Purple      = rgb <0.73, 0.16, 0.96>;
#declare Light_Purple    = rgb <0.87, 0.58, 0.98>;
#declare Very_Light_Purple = rgb <0.94, 0.81, 0.99>;

// Colour spaces, with POV-Ray's macros and results.  Hue H is in degrees;
// saturation, lightness and value in [0, 1]; filter and transmit pass
// through.  The colours are taken as they are (linear values), as
// POV-Ray's macros take them.

// The fully saturated colour of hue H: <R, G, B> on the hue hexagon.
#macro CH2RGB(HH)
  #local H = mod(HH, 360);
  #local H = (H < 0 ? H + 360 : H);
  #switch (H)
    #range (0, 120)
      #local R = (120 - H) / 60;  #local G = H / 60;  #local B = 0;
    #break
    #range (120, 240)
      #local R = 0;  #local G = (240 - H) / 60;  #local B = (H - 120) / 60;
    #break
    #range (240, 360)
      #local R = (H - 240) / 60;  #local G = 0;  #local B = (360 - H) / 60;
    #break
  #end
  <min(R, 1), min(G, 1), min(B, 1)>
#end

// The hue of RGB, whose largest component is Max and whose largest minus
// smallest is Span; 0 for a grey.
#macro CRGB2H(RGB, Max, Span)
  #local H = 0;
  #local R = RGB.red;
  #local G = RGB.green;
  #local B = RGB.blue;
  #if (Span > 0)
    #local H = ((R = Max & G != Max ? (G - B) / Span : 0)
              + (G = Max & B != Max ? 2 + (B - R) / Span : 0)
              + (B = Max & R != Max ? 4 + (R - G) / Span : 0)) * 60;
  #end
  H
#end

// <H, S, L, F, T> to <R, G, B, F, T>
#macro CHSL2RGB(Color)
  #local C = color Color;
  #local S = C.green;
  #local L = C.blue;
  #local Tint = 2 * S * CH2RGB(C.red) + (1 - S) * <1, 1, 1>;
  #if (L < 0.5)
    #local RGB = L * Tint;
  #else
    #local RGB = (1 - L) * Tint + (2 * L - 1) * <1, 1, 1>;
  #end
  <RGB.x, RGB.y, RGB.z, C.filter, C.transmit>
#end

// <R, G, B, F, T> to <H, S, L, F, T>
#macro CRGB2HSL(Color)
  #local C = color Color;
  #local Min = min(C.red, C.green, C.blue);
  #local Max = max(C.red, C.green, C.blue);
  #local L = (Min + Max) / 2;
  #local S = 0;
  #if (L != 0 & L != 1)
    #local S = (Max - Min) / (L < 0.5 ? L * 2 : 2 - L * 2);
  #end
  <CRGB2H(<C.red, C.green, C.blue>, Max, Max - Min), S, L, C.filter,
   C.transmit>
#end

// <H, S, V, F, T> to <R, G, B, F, T>
#macro CHSV2RGB(Color)
  #local C = color Color;
  #local RGB = ((1 - C.green) * <1, 1, 1> + C.green * CH2RGB(C.red)) * C.blue;
  <RGB.x, RGB.y, RGB.z, C.filter, C.transmit>
#end

// <R, G, B, F, T> to <H, S, V, F, T>
#macro CRGB2HSV(Color)
  #local C = color Color;
  #local Min = min(C.red, C.green, C.blue);
  #local Max = max(C.red, C.green, C.blue);
  #local S = (Max != 0 ? (Max - Min) / Max : 0);
  <CRGB2H(<C.red, C.green, C.blue>, Max, Max - Min), S, Max, C.filter,
   C.transmit>
#end

#end
