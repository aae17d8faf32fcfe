#!/usr/bin/env python3
"""Function bodies longer than LIMIT lines (default 100) in the library and tool sources
(tests, examples and generated code excluded), longest first: a brace-matching count, for
the house keeping (issue 33). Usage: python3 scripts/function_lengths.py [ROOT] [LIMIT]"""
import os,re,sys
root=sys.argv[1] if len(sys.argv)>1 else "."; limit=int(sys.argv[2]) if len(sys.argv)>2 else 100
res=[]
ctl=('if','for','while','switch','}','else','return','case','do','namespace','struct','class','enum','union','extern','try','catch','//','#')
for d,_,fs in os.walk(root):
    if any(x in d for x in ('/build','/.git','/generated','/tests','/examples')): continue
    for f in fs:
        if not f.endswith(('.cpp','.hpp')): continue
        p=os.path.join(d,f)
        text=open(p,encoding='utf-8',errors='replace').read()
        # raw string literals (the viewer's page) hold no C++: blank them, keeping the line count
        text=re.sub(r'R"(\w*)\((.*?)\)\1"', lambda m: '""' + '\n' * m.group(0).count('\n'), text, flags=re.S)
        # braces inside string and character literals and comments do not count
        text=re.sub(r'"(?:\\.|[^"\\\n])*"', '""', text)
        text=re.sub(r"'(?:\\.|[^'\\\n])'", "' '", text)
        text=re.sub(r'//[^\n]*', '', text)
        L=text.split('\n')
        depth=0
        i=0
        while i<len(L):
            line=L[i]
            if line.rstrip().endswith('{'):
                k=i
                while k>0 and L[k-1].strip() and not L[k-1].rstrip().endswith((';','{','}',':')) and not L[k-1].strip().startswith(('//','#','template')):
                    k-=1
                start=L[k]; ind=len(start)-len(start.lstrip())
                text=' '.join(x.strip() for x in L[k:i+1])
                if ind in (0,2) and not start.strip().startswith(ctl) and '(' in text and ')' in text and '=' not in text.split('(')[0]:
                    dd=0; j=i
                    while j<len(L):
                        dd+=L[j].count('{')-L[j].count('}')
                        if dd<=0: break
                        j+=1
                    n=j-k+1
                    m=re.findall(r'([\w:~]+)\s*\(', text)
                    name=m[0] if m else '?'
                    res.append((n,name,os.path.relpath(p,root)+':'+str(k+1)))
                    if ind==0: i=j  # skip the body
            i+=1
res.sort(reverse=True)
for n,name,w in res:
    if n>limit: print(n,name,w)
