# centre of mass beyond the end of the link
biped:
  trunk: {length: 0.84, com: 0.9}
